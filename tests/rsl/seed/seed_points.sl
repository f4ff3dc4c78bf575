/*
 * seed_points: the seed's point, vector and normal declarations (section 6.1.2.3) and its
 * printf of a point given in world space.
 * Exercises: an untyped triple as a point initializer, `vector "world" (...)`, `normal 0`,
 * transform() applied to a vector (polymorphic, as the seed says), printf with %p,
 * point - point -> vector, the dot product.
 * With world = current: Ci = (2, 1, 0), Oi = (1, 1, 1), and the printed point is (0,1,0).
 * Fixes against the seed: the second `p1` is renamed p2 (the seed declares p1 twice).
 */
surface seed_points()
{
    point p1 = (1, 1, 1);                     /* current space */
    vector v1 = vector "world" (0, 0, 0);     /* world coordinates */
    normal NN = normal 0;                     /* the scalar is promoted */
    vector dir = transform("world", "current", vector(0, 1, 0));

    point p2 = point "world" (0, 1, 0);
    printf("%p\n", p2);

    vector between = p1 - p2;
    Ci = color(between . between, dir . dir, length(NN));
    Oi = 1 - length(v1);
}
