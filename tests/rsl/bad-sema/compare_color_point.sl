// expect: error 6:12 `==` cannot compare a color with a point
// compare_color_point: an equality test between a color and a point; the caret is at the operator.
surface compare_color_point()
{
    Ci = 0;
    if (Cs == P)
        Ci = 1;
    Oi = Os;
}
