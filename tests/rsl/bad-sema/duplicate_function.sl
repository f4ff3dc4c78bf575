// expect: error 4:7 function `twice(float)` is already defined
// duplicate_function: two definitions of one function with the same parameter types; the caret is at the second name.
float twice(float x) { return 2 * x; }
float twice(float y) { return y + y; }

surface duplicate_function()
{
    Ci = twice(1);
    Oi = Os;
}
