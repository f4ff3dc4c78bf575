/*
 * identifiers: names that a lexer or parser can get wrong: `int` (not a keyword in RSL),
 * `filterwidth` (a macro, never a builtin) used as a call and, without `(`, as a plain
 * variable name, names that start with a keyword (floaty, iffy, returned, colorful, ...),
 * a leading underscore, digits, and case (Kd and kd are different names).
 * Exercises: identifier lexing, `int += ...`, a function-like macro name used without `(`.
 * Expected on a 4x4 grid: Ci = (3, fw = 1/3, 4), Oi = (1, 2, 3).
 */
#define filterwidth(x) max(abs(Du(x) * du) + abs(Dv(x) * dv), 1.0e-6)

surface identifiers(float Kd = 1; float kd = 2;)
{
    float int = 1;
    int += 2;                          /* 3 */
    float fw = filterwidth(s);
    float filterwidth = 4;             /* no ( follows: not the macro */

    float floaty = 1, iffy = 1, returned = 1, colorful = 0, pointy = 0;
    float _private = 0, x2y3 = 0, whiley = 0, format_name = 0, voidness = 0;

    Ci = color(int, fw, filterwidth + colorful + pointy + _private + x2y3 + whiley);
    Oi = color(floaty * Kd, iffy * kd, returned * 3 + format_name + voidness);
}
