/*
 * sqr_dummy: the seed's function parameter example (section 6.1.4.2) in its valid form:
 * sqr() has a parameter without a class, so it takes the class of each argument;
 * uniform_sqr() has a uniform parameter and is called with a uniform argument only.
 * Exercises: a function formal without a class (inlined once uniform, once varying), a
 * `uniform` formal, `;` after the last formal.
 * Expected: Ci = 0.25 + u*u + 0.25 at every point.
 * Fixes against the seed: the shader is named sqr_dummy (the seed reuses `dummy`); its
 * parameter is `tparam` (the seed's `t` would redeclare the predefined texture
 * coordinate); the seed's line `Ci += uniform_sqr( v );`, which must not compile, is left
 * out (it lives in tests/rsl/bad-sema/), and uniform_sqr() is called with the uniform
 * parameter instead. (The seed's comment on that line calls v uniform; v is varying.)
 */
float sqr(float x;) { return x * x; }
float uniform_sqr(uniform float x;) { return x * x; }

surface sqr_dummy(float tparam = 0.5;)
{
    /* inlined in uniform form */
    Ci = sqr(tparam);
    /* inlined in varying form */
    Ci += sqr(u);
    /* a uniform argument for the uniform formal */
    Ci += uniform_sqr(tparam);
    Oi = 1;
}
