// expect: error 7:16 argument 1 of twice: a string cannot be converted to float
// wrong_arg_type: a string passed to a float formal; the caret is at the argument.
float twice(float x) { return 2 * x; }

surface wrong_arg_type()
{
    Ci = twice("abc");
    Oi = Os;
}
