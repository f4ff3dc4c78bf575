/*
 * tuples: untyped triples and 16-tuples whose type comes from the context: initializers of
 * each point-like type and of color, a 16-tuple as a matrix, triples as arguments, a
 * triple of expressions and of parenthesized numbers.
 * Exercises: `(a, b, c)`, `(m00, ..., m33)`, a tuple passed where one type is expected.
 * Expected: q = (1, 2, 3) scaled by diag(1, 2, 3) = (1, 4, 9);
 * Ci = (5, 4, 9) and Oi = (0.25, 0.5, 0.75) at every point.
 */
surface tuples()
{
    point p = (1, 2, 3);
    vector x = (1, 0, 0);
    normal n = (0, 0, 1);
    color c = ((0.25), (0.5), (0.75));
    point uvw = (u, v, u * v);
    matrix m = (1, 0, 0, 0,
                0, 2, 0, 0,
                0, 0, 3, 0,
                0, 0, 0, 1);

    point q = transform(m, p);
    float len = distance((0, 0, 0), (3, 4, 0));

    Ci = color(len + x . n + zcomp(uvw) * 0, ycomp(q), zcomp(q));
    Oi = c;
}
