/*
 * include_header: a shader that takes its parameters, a function and a macro from a header
 * in tests/rsl/include/ (found relative to this file), includes it twice (its guard makes
 * the second time a no-op), and uses a macro inside its parameter list.
 * Exercises: #include "...", include guards, a macro expanding to several parameters
 * followed by more parameters, object-like macros in expressions, the filterwidth() macro.
 * Expected on the canonical grid: Ci = (0.75, luminance(1,1,1) = 1.0, 1), Oi = (fw, fw, fw)
 * with fw = filterwidth(s) = |Du(s) du| + |Dv(s) dv| = du (1/3 on a 4x4 grid).
 */
#include "../include/constructs_common.h"
#include "../include/constructs_common.h"

surface include_header(LIGHTING_PARAMS float Ks = 0.5;)
{
    float fw = filterwidth(s);
    Ci = color(Kd, luminance(Cs), Ka + Ks * 0);
    Oi = fw;
}
