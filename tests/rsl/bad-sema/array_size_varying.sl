// expect: error 5:13 the size of a local array must be a constant, but `u` is varying
// array_size_varying: a local array whose size is a varying global; the caret is at the size.
surface array_size_varying()
{
    float a[u];
    Ci = Cs;
    Oi = Os;
}
