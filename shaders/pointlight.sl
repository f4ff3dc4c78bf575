/*
 * pointlight: the standard point light at `from`, falling off with the inverse square of
 * the distance (L.L is the squared distance inside illuminate).
 * Exercises: illuminate(position), the dot product operator on L.
 */
light pointlight(
    float intensity = 1;
    color lightcolor = 1;
    point from = point "shader" (0, 0, 0);)
{
    illuminate(from) {
        Cl = intensity * lightcolor / (L . L);
    }
}
