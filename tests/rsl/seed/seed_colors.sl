/*
 * seed_colors: the seed's color declarations (section 6.1.2.2): a color in HSV space and a
 * color set from a scalar.
 * Exercises: `color "hsv" (...)`, float -> color promotion, per-channel * and -.
 * hsv (.5, .5, .5) is rgb (.25, .5, .5), so Ci = (.25, .5, .5) * 1 - 0 = (.25, .5, .5).
 * Fixes against the seed: the two variables, both named foo in the seed, are foo and bar.
 */
surface seed_colors()
{
    color foo = color "hsv" (.5, .5, .5);
    color bar = 1; /* (1,1,1) in RGB */

    Ci = foo * bar - (bar - 1);
    Oi = bar;
}
