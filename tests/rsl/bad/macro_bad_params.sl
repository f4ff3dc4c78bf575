// expect: error 3:17 expected a parameter name in the parameter list of macro PAIR, found `)`
// macro_bad_params: a #define whose parameter list ends with a comma.
#define PAIR(a, ) (a)

surface macro_bad_params()
{
    Ci = Cs;
    Oi = Os;
}
