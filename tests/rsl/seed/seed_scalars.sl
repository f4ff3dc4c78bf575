/*
 * seed_scalars: the seed's scalar examples (section 6.1.2.1) in a shader: two floats in one
 * declaration, one of them initialized, and a scalar promoted to a color.
 * Exercises: a declaration list with and without initializers, float -> color promotion.
 * Expected on any grid: Ci = (1, 1, 1), Oi = (1, 1, 1).
 * Fixes against the seed: `frequency` is given a value before use (the seed leaves it
 * uninitialized, which is legal but reads garbage if used).
 */
surface seed_scalars()
{
    float amplitude = 1.0, frequency;
    frequency = 2 * amplitude;

    Ci = 1;
    Oi = frequency / 2;
}
