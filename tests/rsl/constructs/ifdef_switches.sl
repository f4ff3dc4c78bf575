/*
 * ifdef_switches: renderer switches as real shaders write them: #ifdef BMRT, #ifndef,
 * #if defined(...) || defined(...), #elif, #else, and the PREVECTOR idiom that maps vector
 * and normal to point for old compilers. None of BMRT, PRMAN, AQSIS, DELIGHT or PREVECTOR
 * is defined, so every switch takes its last branch; the other branches hold code that
 * would not compile here.
 * Exercises: #ifdef, #ifndef, #if with defined() and ||, !defined, #elif, #else, #endif,
 * #define / #undef.
 * Expected: Ci = (1, 2, 3), Oi = (1, 1, 1).
 */
#ifdef PREVECTOR
#define vector point
#define normal point
#endif

#ifdef BMRT
#define RAYTRACE_OK rayhittest(P, N)
#else
#define RAYTRACE_OK 1
#endif

#ifndef SHADER_VERSION
#define SHADER_VERSION 2
#endif

#if defined(PRMAN) || defined(DELIGHT)
#define BACKEND 10
#elif defined(AQSIS) && !defined(BMRT)
#define BACKEND 20
#else
#define BACKEND 3
#endif

#define TEMPORARY 99
#undef TEMPORARY

surface ifdef_switches()
{
#ifdef BMRT
    Ci = fulltrace(P, I);
#else
    vector up = vector(0, 1, 0);
    Ci = color(RAYTRACE_OK, SHADER_VERSION, BACKEND) + length(up) - 1;
#endif
#ifdef TEMPORARY
    Ci = TEMPORARY;
#endif
    Oi = 1;
}
