// expect: error 7:5 arrays cannot be assigned as a whole (`a = b`)
// array_whole_assign: one array assigned to another; the caret is at the target.
surface array_whole_assign()
{
    float a[2] = { 1, 2 };
    float b[2] = { 3, 4 };
    a = b;
    Ci = a[0];
    Oi = Os;
}
