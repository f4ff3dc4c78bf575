/*
 * indexing: array element reads and writes: with a constant, with a uniform loop counter,
 * with an expression, with a fractional index (rounded down), on a parameter array and on
 * an array of colors.
 * Exercises: `a[i]` as a value and as an assignment target, arraylength(), float indices.
 * Expected: total = 10*.5 + 20*.25 + 30*.125 + 40*.125 = 18.75; a[1.7] writes a[1];
 * Ci = (18.75, 0, 40), Oi = (0, 1, 0).
 */
surface indexing(float weights[3] = { 0.5, 0.25, 0.125 };)
{
    float a[4] = { 10, 20, 30, 40 };
    color cols[2] = { color(1, 0, 0), color(0, 1, 0) };
    uniform float i;
    float total = 0;

    for (i = 0; i < arraylength(a); i += 1)
        total += a[i] * weights[min(i, 2)];

    a[1.7] = 0;                    /* the index is rounded down: a[1] */
    a[3 - 1] = a[0] * 3;           /* a[2] = 30 */

    Ci = color(total, a[1], a[arraylength(a) - 1]);
    Oi = cols[1] + cols[0] * (a[2] - 30);
}
