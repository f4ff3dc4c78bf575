/*
 * illuminate_point: a light using the non-oriented illuminate(position): light in every
 * direction from a point, with L (from the light to the surface point) in the body.
 * Exercises: illuminate(P) with a block body and a space-qualified default position.
 * Expected with shader space = current and Ps = (u, v, 1): L = Ps, Cl = 0.5 / (u*u+v*v+1).
 */
light illuminate_point(
    float intensity = 0.5;
    point from = point "shader" (0, 0, 0);)
{
    illuminate(from) {
        Cl = intensity / (L . L);
    }
}
