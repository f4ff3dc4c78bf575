/*
 * type_surface: the smallest surface shader that sets both results.
 * Exercises: the `surface` shader type with an empty parameter list.
 * Expected: Ci = (0.5, 0.5, 0.5) * Cs, Oi = Os.
 */
surface type_surface()
{
    Ci = 0.5 * Cs;
    Oi = Os;
}
