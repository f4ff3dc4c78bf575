a /* one */ b
c /* multi
line */ d
"/* not a comment */" e
#define LONG 1 + \
  2
LONG
spl\
iced
f /* x */ /* y */g
#define CMT(x) x /* in a body */ + 1
CMT(2)
