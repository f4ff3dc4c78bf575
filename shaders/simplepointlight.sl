/*
 * simplepointlight: the seed chapter's point light (its Listing 6.2): an inverse-square
 * point light always placed at the origin of shader space, so it is positioned with the
 * scene transform instead of a parameter. Renamed from the seed's `pointlight` so it does
 * not clash with the standard pointlight, which has a `from` parameter.
 * Exercises: illuminate() on a space-qualified point built from a scalar.
 */
light simplepointlight(
    float intensity = 1;
    color lightcolor = 1;)
{
    illuminate(point "shader" 0) {
        Cl = intensity * lightcolor / (L . L);
    }
}
