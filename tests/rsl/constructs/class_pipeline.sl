/*
 * class_pipeline: a shader object with the lighting pipeline methods instead of surface():
 * prelighting() sets the pattern, lighting() works on it, postlighting() adjusts it; a
 * public method is called from another method by its plain name.
 * Exercises: the prelighting / lighting / postlighting methods, a method calling a public
 * method of its own class.
 * Expected when the three run in order: Ci = base * 3 = (0.6, 1.2, 1.8), Oi = (1, 1, 1).
 */
class class_pipeline(color base = color(0.2, 0.4, 0.6);)
{
    public color tint(float amount)
    {
        return mix(base, Cs, amount);
    }

    public void prelighting(output color Ci, Oi)
    {
        Ci = tint(0);
        Oi = 1;
    }

    public void lighting(output color Ci, Oi)
    {
        Ci *= 3;
    }

    public void postlighting(output color Ci, Oi)
    {
        Ci += tint(1) * 0;
    }
}
