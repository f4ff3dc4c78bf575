// expect: error 5:15 cannot initialize the float `x` with a string
// string_to_float: a string used as the initial value of a float; the caret is at the value.
surface string_to_float()
{
    float x = "abc";
    Ci = x;
    Oi = Os;
}
