// expect: error 3:17 `#` in macro SHOW must be followed by one of its parameters
// stringize_non_param: the # operator applied to a name that is not a parameter of the macro.
#define SHOW(x) #y

surface stringize_non_param()
{
    Ci = Cs;
    Oi = Os;
}
