// expect: error 5:26 too many initializers: the array `a` has 2 elements but 3 values are given
// array_too_many_initializers: a sized array with a longer initializer list; the caret is at the first value too many.
surface array_too_many_initializers()
{
    float a[2] = { 1, 2, 3 };
    Ci = a[0];
    Oi = Os;
}
