#define ONE 1
#define ZERO 0
#if ONE
a
#elif 1/0
not_b
#else
not_c
#endif
#if ZERO
not_d
#elif ONE + 1 == 2
e
#else
not_f
#endif
#if 0
#if 1
not_g
#elif 1/0
#else
not_h
#endif
don't stop at "unbalanced quotes
#bogus directive is fine here
int c = 'x
/* a comment with #endif inside */
#elif 0
not_i
#else
j
#endif
#ifdef ONE
k
#endif
#ifndef ONE
not_l
#else
m
#endif
#if defined(ONE) && defined ZERO && !defined(THREE)
n
#endif
#if UNKNOWN_NAME == 0 && 'a' == 97 && '\n' == 10
o
#endif
#if (2 + 3) * 4 == 20 ? 1 : 0
p
#endif
#define F(x) x
#if F(1) || F
q
#endif
#if F(0) || F
not_r
#endif
#if -1 < 0u
not_s
#elif 0x10 == 16 && 010 == 8
t
#endif
