/*
 * if0_ccode: C code kept inside #if 0 the way shared headers keep it: it must be skipped
 * without being parsed as RSL, including directives inside it (#include of a missing
 * file, #error, an unknown directive) except for the nesting of #if / #ifdef / #endif.
 * Exercises: #if 0 ... #endif, #if 0 ... #else ... #endif, skipped nested conditionals.
 * Expected: Ci = (1, 1, 1), Oi = (1, 1, 1).
 */
#if 0
#include <stdio.h>
#include "no_such_header.h"

static int clamp_int(int x, int lo, int hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

int main(int argc, char **argv)
{
    int i, total = 0;
    for (i = 0; i < argc; i++)
        total += clamp_int(i % 3, 0, 1) & 0xff;
    printf("%d %c\n", total, '%');
    return 0;
}
#ifdef SOMETHING
#error this must not fire: it is inside #if 0
#else
#frobnicate unknown directives are fine when skipped
#endif
#endif

#if 0
surface if0_ccode() { this is not RSL at all }
#else
surface if0_ccode()
{
    Ci = 1;
    Oi = 1;
}
#endif
