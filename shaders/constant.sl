/*
 * constant: the standard unlit surface. The surface colour, scaled by its opacity, is the
 * result; no light is looked at.
 * Exercises: an empty parameter list, the surface globals Cs, Os, Ci, Oi.
 */
surface constant()
{
    Oi = Os;
    Ci = Os * Cs;
}
