#define STR(x) #x
#define XSTR(x) STR(x)
#define CAT(a, b) a ## b
#define CAT3(a, b, c) a ## b ## c
#define VERSION 3
STR(hello world)
STR(  spaced   out  )
STR("quoted" and 'c' and \n)
STR()
XSTR(VERSION)
STR(VERSION)
CAT(foo, bar) CAT(x, 1) CAT(, y) CAT(z, ) CAT(,)
CAT3(a, b, c) CAT3(1, , 2)
CAT(VER, SION)
CAT(+, =) CAT(<, <=)
CAT(., x)
STR(a
    b)
