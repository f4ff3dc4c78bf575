/* Straight-line code: uniform and varying locals, a conversion, a parameter default that
   folds (radians(30)), compound assignment, a barrier. */
surface straight_line(float freq = 8; float angle = radians(30); color tint = color(1, .5, .2))
{
    uniform float k = freq * 2 * PI;
    float h = sin(s * k) * 0.5 + 0.5;
    float slope = Du(h);
    h *= 2;
    Ci = tint * h * (slope + angle);
    Oi = Os;
}
