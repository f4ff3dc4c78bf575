// expect: error 3:7 function `half` returns float but has no return statement
// missing_return: a non-void function without any return; the caret is at the function name.
float half(float x)
{
    float y = x / 2;
}

surface missing_return()
{
    Ci = half(1);
    Oi = Os;
}
