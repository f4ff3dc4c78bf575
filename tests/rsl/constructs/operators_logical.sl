/*
 * operators_logical: relations and the logical operators: < <= > >= == != on floats, == and
 * != on colors, points, strings, matrices and shader handles; && binding tighter than ||;
 * ! on a relation and on a parenthesized logical expression.
 * Exercises: every relational and logical operator and their relative precedence.
 * Expected: all 12 checks hold, so Ci = (1, 1, 1), Oi = (1, 1, 1).
 */
surface operators_logical()
{
    float a = 2, b = 3;
    float ok = 0;

    if (a < b) ok += 1;
    if (a <= 2 && b >= 3) ok += 1;
    if (b > a && !(a > b)) ok += 1;
    if (a == 2 && a != b) ok += 1;
    /* && before ||: true || (false && false); (true || false) && false would fail */
    if (a > 1 || a < 0 && b > 5) ok += 1;
    /* ! applies to the whole parenthesized expression */
    if (!(a > 1 && b > 5)) ok += 1;
    if (Cs == color(1, 1, 1) || Cs != color(1, 1, 1)) ok += 1;
    if (point(1, 2, 3) == point(1, 2, 3)) ok += 1;
    if ("abc" != "abd") ok += 1;
    if (matrix 1 == matrix (1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1)) ok += 1;
    if (!(a > b) && !(b < a) || a == b) ok += 1;
    if (getshader("no_such_handle") == null) ok += 1;

    Ci = ok / 12;
    Oi = 1;
}
