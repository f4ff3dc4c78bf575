// expect: error 7:5 `alpha` can only be written by an imager shader
// alpha_in_surface: a surface shader writing alpha.
surface alpha_in_surface()
{
    Ci = Cs;
    Oi = Os;
    alpha = 1;
}
