/*
 * macros_object: object-like macros: a chain of macros expanding into each other, an
 * identical redefinition (allowed), #undef followed by a different definition, a macro
 * that mentions its own name (expanded once only, as in C), a macro named like a builtin
 * function, and a macro with an empty body.
 * Exercises: #define, #undef, redefinition, self-reference, empty expansions.
 * Expected with Kd = 0.5: Ci = (Kd * 2 = 1, 6, tan(0.5) = 0.5463), Oi = (1, 1, 1).
 */
#define BASE 2
#define DOUBLE_BASE (BASE * 2)
#define SIX (DOUBLE_BASE + BASE)
#define SIX (DOUBLE_BASE + BASE)
#define LIMIT 1
#undef LIMIT
#define LIMIT 5
#define tan(x) (sin(x) / cos(x))
#define NOTHING

surface macros_object(float Kd = 0.5;)
{
    float limited = min(SIX, LIMIT + 1) NOTHING;
/* defined here, after the parameter list, so that the parameter itself is not renamed */
#define Kd (Kd * 2)
    Ci = color(Kd, limited, tan(0.5));
    Oi = 1 NOTHING;
}
