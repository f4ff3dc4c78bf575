// expect: error 7:9 `L` is read-only in a surface shader
// write_L_in_surface: an assignment to L inside an illuminance loop of a surface, where L is read-only.
surface write_L_in_surface()
{
    Ci = 0;
    illuminance(P) {
        L = vector(0, 0, 1);
        Ci += Cl;
    }
    Oi = 1;
}
