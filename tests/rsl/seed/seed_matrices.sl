/*
 * seed_matrices: the seed's matrix initializations (section 6.1.2.4): from a scalar, from
 * sixteen values, in a named space.
 * Exercises: `matrix m = 1`, `matrix m = 0`, `matrix "object" 1`, a 16-element tuple with a
 * space, transform(matrix, point), comp() on a matrix.
 * With shader and object spaces equal to current: Ci = (1, 0, 7) where 7 = m2[3][0] + 1 is
 * the x of (1,0,0) moved by the translation row of m2.
 * Fixes against the seed: none needed (m2's elements are numbers here, not names).
 */
surface seed_matrices()
{
    matrix identity = 1;
    matrix zero = 0;
    matrix obj_reference_frame = matrix "object" 1;
    matrix m2 = matrix "shader" (1, 0, 0, 0,
                                 0, 1, 0, 0,
                                 0, 0, 1, 0,
                                 6, 0, 0, 1);

    point moved = transform(m2, point(1, 0, 0));
    Ci = color(comp(identity, 2, 2), comp(zero, 1, 1), xcomp(moved));
    Oi = comp(obj_reference_frame, 0, 0);
}
