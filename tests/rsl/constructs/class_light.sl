/*
 * class_light: a light written as a shader object: its light() method runs an illuminate
 * statement, so it can be called through a handle (see getlights_loop.sl) or used as a
 * light source.
 * Exercises: a `light` method with output L and Cl, illuminate inside a method.
 * Expected at Ps = (u, v, 1) with shader space = current: Cl = 1 / (u*u + v*v + 1).
 */
class class_light(
    float intensity = 1;
    color lightcolor = 1;
    point from = point "shader" (0, 0, 0);)
{
    public void light(output vector L; output color Cl)
    {
        illuminate(from) {
            Cl = intensity * lightcolor / (L . L);
        }
    }
}
