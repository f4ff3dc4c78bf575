// expect: error 6:5 `illuminate` can only be used in a light shader
// illuminate_in_surface: an illuminate statement in a surface shader.
surface illuminate_in_surface()
{
    Ci = 0;
    illuminate(P) {
        Ci += 1;
    }
    Oi = Os;
}
