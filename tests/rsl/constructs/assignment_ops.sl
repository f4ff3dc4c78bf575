/*
 * assignment_ops: every assignment operator (= += -= *= /=) on floats, colors, points and
 * array elements, and a chained assignment (assignment is right associative and has a
 * value).
 * Exercises: = += -= *= /=, assignment to `name[index]`, `y = z = 4`.
 * Expected: Ci = (6, 8, 36), Oi = (0.5, 0.375, 0.5); p ends at (0, 2, 3).
 */
surface assignment_ops()
{
    float x = 10;
    x += 5;                        /* 15 */
    x -= 3;                        /* 12 */
    x *= 2;                        /* 24 */
    x /= 4;                        /* 6 */

    color c = 1;
    c *= color(0.5, 0.25, 1);      /* (0.5, 0.25, 1) */
    c += 0.5;                      /* (1, 0.75, 1.5) */
    c -= color(0, 0, 0.5);         /* (1, 0.75, 1) */
    c /= 2;                        /* (0.5, 0.375, 0.5) */

    point p = 0;
    p += vector(1, 2, 3);
    p -= vector(1, 0, 0);          /* (0, 2, 3) */
    p *= 2;                        /* (0, 4, 6) */
    p /= 2;                        /* (0, 2, 3) */

    float arr[3] = { 1, 2, 3 };
    arr[1] += 10;                  /* 12 */
    arr[2] *= arr[1];              /* 36 */
    arr[0] = arr[0] - 1;           /* 0 */

    float y, z;
    y = z = 4;

    Ci = color(x, y + z + arr[0] + xcomp(p), arr[2]);
    Oi = c;
}
