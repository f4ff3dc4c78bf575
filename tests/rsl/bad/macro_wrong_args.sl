// expect: error 7:15 macro ADD takes 2 arguments but 1 was given
// macro_wrong_args: a function-like macro called with too few arguments; the caret is at the macro name.
#define ADD(a, b) ((a) + (b))

surface macro_wrong_args()
{
    float x = ADD(1);
    Ci = x;
    Oi = Os;
}
