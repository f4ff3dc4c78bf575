#define F(a, b) a b
F(1)
F(1, 2, 3)
#define NONE() x
NONE(1)
#define
#define 3 x
#define defined 1
#define G(a, a) a
#define H(a b) a
#define I(a, ) a
#define J(a
#define K(a) #b
#define L ## x
#define M x ##
#define N(a) __VA_ARGS__
#define O(...) __VA_ARGS__
O(1, 2)
F(3,
#undef F
end
