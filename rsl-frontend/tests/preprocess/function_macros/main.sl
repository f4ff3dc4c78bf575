#define MAX(a, b) ((a) > (b) ? (a) : (b))
#define SQ(x) ((x) * (x))
#define CALL(f, x) f(x)
#define NOARGS() done
#define ID(x) x
float m = MAX(1, SQ(2));
float n = MAX(
    f(1, 2),
    3) + 1;
CALL(SQ, y + 1)
NOARGS() NOARGS ( ) NOARGS
ID
(z)
ID;
ID((a, b))
ID()
SQ(SQ(t))
