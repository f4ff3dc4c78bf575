/*
 * operators_arith: every arithmetic operator on each type it is defined for: + - * / on
 * floats, colors (per channel), points and vectors; . (dot product) on vectors, normals,
 * points and colors; ^ (cross product); * and / on matrices, 1/m as the inverse; unary -.
 * Exercises: the binary operators + - * / . ^ and unary -, point - point -> vector,
 * point + vector -> point, float promotion in mixed operands.
 * Expected: Ci = (5, 2, 3) and Oi = (1, 1, 1) at every point (see the comments).
 */
surface operators_arith()
{
    float a = 6, b = 4;
    float fsum = a + b - a * b / 8;            /* 10 - 3 = 7 */
    float fneg = -a + - -b;                    /* -6 + 4 = -2 */

    color c = color(1, 2, 3) * color(2, 1, 0.5) + 1 - color(1, 1, 1) / 2;
                                               /* (2,2,1.5) + 1 - 0.5 = (2.5, 2.5, 2) */
    float cdot = c . color(1, 0, 0);           /* 2.5 */

    point p = point(1, 2, 3);
    point q = point(1, 1, 1);
    vector d = p - q;                          /* (0, 1, 2) */
    point r = q + d * 2;                       /* (1, 3, 5) */
    vector x = vector(1, 0, 0), y = vector(0, 1, 0);
    vector z = x ^ y;                          /* (0, 0, 1) */
    normal n = normal(0, 0, 2);
    float ndot = n . z;                        /* 2 */
    float pdot = p . q;                        /* 6 */

    matrix m = (2, 0, 0, 0,  0, 2, 0, 0,  0, 0, 2, 0,  1, 1, 1, 1);
    matrix one = m / m;                        /* the identity */
    matrix inv = 1 / m;
    matrix back = m * inv;                     /* the identity */
    point mp = transform(m * inv, p);          /* p again */

    Ci = color(fsum + fneg,                    /* 5 */
               cdot - 0.5,                     /* 2 */
               ndot + pdot / 6);               /* 3 */
    Oi = color(comp(one, 0, 0), comp(back, 3, 3), xcomp(r) + zcomp(mp) - 3);
}
