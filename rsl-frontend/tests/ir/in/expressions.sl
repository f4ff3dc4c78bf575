/* Effects inside expressions: nested assignments hoisted in evaluation order, && whose right
   side calls a function (runs only when the left side is true), ?: with a call in one arm,
   an earlier operand saved before a later one changes its variable. */
float bumped(output float x) { x += 1; return x; }

surface expressions()
{
    float a, b, c;
    a = b = c = u;
    float d = (a += 1) * 2;
    float e = (u > 0.5 && bumped(d) > 2) ? 1 : 0;
    float f = d + bumped(d);
    Ci = a + b + c + d + e + f;
    Oi = 1;
}
