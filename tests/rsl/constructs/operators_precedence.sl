/*
 * operators_precedence: expressions whose value depends on the precedence and
 * associativity of the operators: . above *, ^ between * and +, unary - above ., left
 * associativity of - and /, and casts binding tighter than *.
 * Exercises: precedence-sensitive combinations of + - * / . ^ and unary -.
 * Expected: Ci = (14, 20, -5), Oi = (1, 3, 1) (each line says what a wrong parse gives).
 */
surface operators_precedence()
{
    float a = 2, b = 3, c = 4;
    float r1 = a + b * c;          /* 14   ((a + b) * c would be 20) */
    float r2 = (a + b) * c;        /* 20 */
    float r3 = a - b - c;          /* -5   (a - (b - c) would be 3) */
    float r4 = c / a / a;          /* 1    (c / (a / a) would be 4) */

    vector x = (1, 0, 0), y = (0, 1, 0), z = (0, 0, 1);
    /* . binds tighter than *: (x . x) * z = z; x . (x * z) would be 0 */
    vector r5 = x . x * z;
    /* ^ binds looser than * and tighter than +: x + (y ^ (z * 2)) = (3, 0, 0);
       (x + y) ^ (z * 2) would be (2, -2, 0) */
    vector r6 = x + y ^ z * 2;
    /* unary - binds tighter than .: (-x) . x = -1 */
    float r7 = -x . x;
    /* a cast binds tighter than *: (float 3) * 2 */
    float r8 = float 3 * 2 - 5;    /* 1 */

    Ci = color(r1, r2, r3);
    Oi = color(r4 * zcomp(r5), xcomp(r6) + ycomp(r6) + r7 + 1, r8);
}
