// expect: error 5:15 `->` needs a shader handle, but `Kd` is a float
// arrow_on_float: the arrow operator applied to a float; the caret is at the value left of `->`.
surface arrow_on_float(float Kd = 0.5;)
{
    float g = Kd->gain;
    Ci = g;
    Oi = Os;
}
