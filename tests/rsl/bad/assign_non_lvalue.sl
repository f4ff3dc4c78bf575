// expect: error 6:5 cannot assign to `1`: the left side of `=` must be a variable or an array element
// assign_non_lvalue: an assignment whose target is a number.
surface assign_non_lvalue()
{
    float x = 2;
    1 = x;
    Ci = x;
    Oi = Os;
}
