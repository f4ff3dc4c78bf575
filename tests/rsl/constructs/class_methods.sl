/*
 * class_methods: a shader object with several methods: construct() and begin() for set-up,
 * displacement() handing a value to surface() through a member, a public method returning
 * a value, a private helper, public constant members (one with an initializer, one set in
 * construct()), and `this` passed to a function.
 * Exercises: `class`, `public`, `constant`, members shared between methods, `this`.
 * Expected with the defaults, running displacement() then surface() on one instance:
 * bump = 0.5 * s, so Ci = (2, 0.5 * s, 1), Oi = (1, 1, 1).
 */
float has_tint(shader self)
{
    return hasmethod(self, "tint");
}

class class_methods(
    float Kd = 0.8;
    color base = color(0.2, 0.4, 0.6);)
{
    public constant float version = 2;
    public constant float scale;
    uniform float grid_calls = 0;
    varying float bump = 0;

    float helper(float x) { return x * scale; }

    public void construct()
    {
        scale = 2 * Kd;              /* 1.6 */
    }

    public void begin()
    {
        grid_calls += 1;
    }

    public void displacement(output point P; output normal N)
    {
        bump = 0.5 * s;
        P += 0.01 * bump * normalize(N);
        N = calculatenormal(P);
    }

    public color tint(float amount)
    {
        return mix(base, Cs, amount);
    }

    public void surface(output color Ci, Oi)
    {
        Ci = color(version, bump, helper(1) / scale) * has_tint(this);
        Oi = 1;
    }
}
