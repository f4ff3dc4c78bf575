/*
 * seed_a_plus_b: the seed's polymorphic function pair: a_plus_b() for floats and for
 * colors; each call picks the version that matches its argument types.
 * Exercises: overloading on argument types, `,` between formals of one group.
 * Expected: f = 3 and c = Cs + (0.5, 0.25, 0) = (1.5, 1.25, 1) on the canonical grid, so
 * Ci = (1.5, 1.25, 1) / 3 * f = (1.5, 1.25, 1).
 * Fixes against the seed: none.
 */
float a_plus_b( float a, b; ) { return a+b; }
color a_plus_b( color a, b; ) { return a+b; }

surface seed_a_plus_b()
{
    float f = a_plus_b(1, 2);
    color c = a_plus_b(Cs, color(0.5, 0.25, 0));
    Ci = c / 3 * f;
    Oi = 1;
}
