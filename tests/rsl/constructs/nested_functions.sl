/*
 * nested_functions: functions defined inside a function, inside a shader body and inside
 * a nested function; two nested functions with the same name in different enclosing
 * functions; `extern` declarations that reach a shader parameter, an outer local and a
 * variable two levels out.
 * Exercises: nested function definitions, `extern` with and without a storage class.
 * Expected with Kd = 0.8: outer_scale(4) = 6, other_half(4) = 1, apply(1) = 1.6,
 * shade_it((0,0,1)) = (0, 0, 3); Ci = (6 + 1, 1.6, 3), Oi = (1, 1, 1).
 */
float outer_scale(float x)
{
    float half(float y) { return y / 2; }
    return half(x) * 3;
}

float other_half(float x)
{
    float half(float y) { return y / 4; }    /* not the half() of outer_scale */
    return half(x);
}

surface nested_functions(float Kd = 0.8;)
{
    float boost = 2;

    float apply(float x)
    {
        extern float boost;
        extern uniform float Kd;
        return x * boost * Kd;
    }

    color shade_it(color c)
    {
        extern float boost;
        float inner(float k)
        {
            extern float boost;
            return k + boost;
        }
        return c * inner(1);
    }

    Ci = color(outer_scale(4) + other_half(4), apply(1), 0) + shade_it(color(0, 0, 1));
    Oi = 1;
}
