#define PI 3.14159
#define TWO_PI (2 * PI)
#define EMPTY
#define foo (4 + foo)
#define a b
#define b a
float x = TWO_PI;
float y = foo;
a b EMPTY a
#define PI 3.14159
#define PI 3.14
#undef TWO_PI
TWO_PI PI
#undef NOT_DEFINED
x-EMPTY-y
-PI
