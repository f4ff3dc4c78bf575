// expect: error 5:10 cannot assign a point to a color (`P` to `Ci`)
// point_to_color: a point assigned to a color, which RSL does not convert; the caret is at the value.
surface point_to_color()
{
    Ci = P;
    Oi = Os;
}
