/* Parameter defaults: literals, a call that folds, arithmetic on PI, a space conversion
   computed once per instance, an array, an output parameter, a string. */
surface defaults(float Ka = 1;
                 float angle = radians(45);
                 float half_turn = PI / 2;
                 point origin = point "shader" (0, 0, 0);
                 float weights[3] = {0.25, 0.5, 0.25};
                 string mapname = "";
                 color tint = color(1, 0.5, 0);
                 output varying float coverage = 0)
{
    coverage = u * weights[1];
    Ci = tint * Ka * cos(angle) * half_turn * xcomp(P - origin);
    Oi = 1;
}
