// expect: error 5:5 function `f` returns float: `return` needs a value
// return_without_value: a bare return in a function that returns a float.
float f(float x)
{
    return;
}

surface return_without_value()
{
    Ci = f(1);
    Oi = Os;
}
