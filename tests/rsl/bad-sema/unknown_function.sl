// expect: error 5:10 unknown function `frobnicate`
// unknown_function: a call of a function that is neither defined nor a builtin.
surface unknown_function()
{
    Ci = frobnicate(Cs);
    Oi = Os;
}
