/*
 * seed_if_else: the seed's conditional execution (section 6.1.5.1): `if` with and without
 * an `else` part, with single statements and with blocks.
 * Exercises: if, if/else, a varying condition (on u), a uniform condition (on a parameter).
 * Expected with the defaults: Ci = (1, 0, 1) where u > 0.5 and (0, 1, 1) elsewhere.
 * Fixes against the seed: none (the seed shows only the general form).
 */
surface seed_if_else(float threshold = 0.5;)
{
    Ci = 0;
    if (u > threshold)
        Ci = color(1, 0, 0);
    else {
        Ci = color(0, 1, 0);
    }
    if (threshold > 0)
        Ci += color(0, 0, 1);
    Oi = 1;
}
