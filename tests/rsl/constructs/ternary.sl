/*
 * ternary: the conditional operator, with a uniform and with a varying condition, nested in
 * its else part (right associative), with color operands, and as a function argument.
 * Exercises: `?:`, its precedence below || and above =.
 * Expected: Ci = (3, 30, u > 0.5 ? 1 : 0), Oi = (1, 0, 0) at every point.
 */
surface ternary()
{
    float a = 2, b = 3;
    float bigger = a > b ? a : b;                          /* 3 */
    float chained = a > 2 ? 10 : b > 5 ? 20 : 30;          /* 30 */
    float side = u > 0.5 ? 1 : 0;                          /* varying */
    color pick = a < b || a > 10 ? color(1, 0, 0) : color(0, 1, 0);

    Ci = color(bigger, chained, max(side, a > 100 ? 1 : 0));
    Oi = pick;
}
