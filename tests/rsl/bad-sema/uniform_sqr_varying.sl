// expect: error 10:23 varying argument `v` passed to the uniform parameter `x` of uniform_sqr
// uniform_sqr_varying: the seed's line that must not compile: a varying value (v) for a uniform formal.
float sqr(float x;) { return x * x; }
float uniform_sqr(uniform float x;) { return x * x; }

surface uniform_sqr_varying(float tparam = 0.5;)
{
    Ci = sqr(tparam);
    Ci += sqr(u);
    Ci += uniform_sqr(v);
    Oi = 1;
}
