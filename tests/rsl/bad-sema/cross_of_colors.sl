// expect: error 5:18 `^` (cross product) is not defined for colors
// cross_of_colors: the cross product applied to two colors; the caret is at the operator.
surface cross_of_colors()
{
    color c = Cs ^ Os;
    Ci = c;
    Oi = Os;
}
