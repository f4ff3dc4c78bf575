/*
 * type_displacement: a displacement shader moving P along the normal and recomputing N.
 * Exercises: the `displacement` shader type, writing P and N.
 * Expected on the canonical grid (N = (0, 0, -1)): P = (u, v, 1 - 0.1 * s), and N is the
 * normal of the displaced surface.
 */
displacement type_displacement(float height = 0.1;)
{
    P += height * s * normalize(N);
    N = calculatenormal(P);
}
