/*
 * storage_classes: every storage class: uniform and varying class parameters, constant
 * members (one public, one set in construct()), uniform and varying members, uniform and
 * varying locals, locals with the default class, output method formals, and an extern
 * declaration naming a uniform local.
 * Exercises: `uniform`, `varying`, `constant`, `public constant`, `output`, `extern`.
 * Expected with the defaults: Ci = (4, 2, 2), Oi = (u, u, u) * 0 + 1 = (1, 1, 1).
 */
class storage_classes(
    uniform float base = 1;
    varying float ramp = 0;)
{
    constant float m_once;
    public constant float m_public_const = 2;
    uniform float m_grid = 0;
    varying float m_point = 0;

    public void construct()
    {
        m_once = 4 * base;
    }

    public void begin()
    {
        m_grid = base * 2;
    }

    public void surface(output color Ci; output color Oi)
    {
        uniform float uu = m_grid;           /* 2 */
        varying float vv = u + ramp;
        float by_default = vv * uu;          /* varying: a local in a method */

        float scaled(float x)
        {
            extern uniform float uu;
            return x * uu;
        }

        m_point = by_default;
        Ci = color(m_once, scaled(1), m_public_const);
        Oi = m_point * 0 + 1;
    }
}
