// expect: error 7:10 twice takes 1 argument but 2 were given
// wrong_arg_count: a user function called with too many arguments; the caret is at the function name.
float twice(float x) { return 2 * x; }

surface wrong_arg_count()
{
    Ci = twice(1, 2);
    Oi = Os;
}
