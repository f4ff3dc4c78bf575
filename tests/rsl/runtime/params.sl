/* Parameters set by name at run time: unknown names and wrong types are errors. */
surface params(float Kd = 0.5; color tint = color(1, 0.5, 0.25); string label = "a";
               float weights[2] = { 1, 2 }; varying float w = 1;)
{
    Ci = Kd * tint * (weights[0] + weights[1]) * w;
    Oi = 1;
}
