/* if / else if / else with uniform and varying conditions, and ?: as a select and, when an
   arm calls a function, as an if into a temporary. */
float twice(float x) { return 2 * x; }

surface if_else_chain(float mode = 1)
{
    float a = 0;
    if (mode == 0)
        a = 1;
    else if (u > 0.5)
        a = 2;
    else
        a = 3;
    float b = (v > 0.5) ? 1 : 0;
    float c = (mode > 0) ? twice(u) : 0;
    Ci = color(a, b, c);
    Oi = 1;
}
