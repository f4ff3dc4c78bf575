#endif
#else
#elif 1
#if 1
#else
#else
#endif
#if 1
#else
#elif 1
#endif
#if
#endif
#ifdef
#endif
#ifdef 3
#endif
#if 1 / 0
#endif
#if 1 +
#endif
#if (1
#endif
#if 1 2
#endif
#if "str"
#endif
#if 1.5
#endif
#if defined
#endif
#if defined(X
#endif
#ifdef X extra
#endif
#if 0
#else junk2
#endif junk
#if 1
unclosed
