/*
 * function_macro: function-like macros: several parameters, a parameter used twice,
 * arguments with nested parentheses and commas inside them, a macro calling another,
 * stringizing with # (whitespace inside the argument becomes single spaces, and quotes and
 * backslashes in it are escaped), and a function-like macro name used without `(`, which
 * is not expanded.
 * Exercises: #define NAME(params), #x, adjacent literals produced by #.
 * Expected: Ci = (5, 9, 1 + 1 + 1 + 1) = (5, 9, 4), Oi = (1, 1, 1). The printf prints
 * "a + b = " and then 5 in %f format, once per point.
 */
#define ADD(a, b) ((a) + (b))
#define SQUARE(x) ((x) * (x))
#define SUMSQ(a, b) ADD(SQUARE(a), SQUARE(b))
#define SHOW(expr) printf(#expr " = %f\n", expr)
#define NAME_OF(x) #x

surface function_macro()
{
    float SQUARE = 1;     /* not an invocation: no ( follows the name */
    float a = 2, b = 3;
    SHOW(a + b);
    string spaced = NAME_OF(  a   +
                              b  );
    string quoted = NAME_OF("map.tex");
    string slashed = NAME_OF('\n');

    Ci = color(ADD(a, b),
               SUMSQ(max(a, 3), min(ADD(a, b), 0)),
               (spaced == "a + b" ? 1 : 0)
               + (quoted == "\"map.tex\"" ? 1 : 0)
               + (slashed == "'\\n'" ? 1 : 0)
               + SQUARE);
    Oi = 1;
}
