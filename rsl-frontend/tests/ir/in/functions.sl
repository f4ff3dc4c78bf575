/* Inlined functions: one copy per call; parameters take the class of their arguments; an
   early return under a varying condition makes the result varying; output parameters are
   the caller's variables, also when the same variable is passed twice. */
float sqr(float x) { return x * x; }

float clip(float x) {
    if (x > 1)
        return 1;
    return x;
}

void split(float x; output float lo; output float hi) {
    lo = x - 1;
    hi = x + 1;
}

void bump(output float a; float b) {
    a = a + b;
}

surface functions(float tp = 0.5)
{
    float q = sqr(tp);
    float r = sqr(u);
    float c = clip(tp);
    float d = clip(v);
    float lo, hi;
    split(u, lo, hi);
    float z = 1;
    bump(z, z);
    split(tp, z, z);
    Ci = q + r + c + d + lo + hi + z;
    Oi = 1;
}
