/*
 * constructs_common.h: a shared header for tests/rsl/constructs/include_header.sl, written
 * the way shader library headers are: an include guard, object-like macros, a macro that
 * expands to shader parameters, a filterwidth() macro, a nested #include resolved relative
 * to this header's own folder, and a function definition.
 */
#ifndef CONSTRUCTS_COMMON_H
#define CONSTRUCTS_COMMON_H 1

#include "constructs_colors.h"

#define DEFAULT_KD 0.75
#define MINFILTERWIDTH 1.0e-6
#define LIGHTING_PARAMS float Ka = 1; float Kd = DEFAULT_KD;
#define filterwidth(x) max(abs(Du(x) * du) + abs(Dv(x) * dv), MINFILTERWIDTH)

float luminance(color c)
{
    return LUMA_R * comp(c, 0) + LUMA_G * comp(c, 1) + LUMA_B * comp(c, 2);
}

#endif /* CONSTRUCTS_COMMON_H */
