// expect: error 7:17 recursive call of `fact`: RSL functions cannot call themselves
// recursion: a function that calls itself; the caret is at the recursive call.
float fact(float x)
{
    float r = 1;
    if (x > 1)
        r = x * fact(x - 1);
    return r;
}

surface recursion()
{
    Ci = fact(3);
    Oi = Os;
}
