#define LOG(fmt, ...) printf(fmt, __VA_ARGS__)
#define ALL(...) f(__VA_ARGS__)
#define COUNT(...) #__VA_ARGS__
LOG("%d %d", 1, 2)
LOG("none")
ALL()
ALL(a, (b, c), d)
COUNT(x,y, z)
