// expect: error 5:5 `continue` outside of a loop
// continue_outside_loop: a continue in a function with no loop around it.
float f(float x)
{
    continue;
    return x;
}

surface continue_outside_loop()
{
    Ci = f(1);
    Oi = Os;
}
