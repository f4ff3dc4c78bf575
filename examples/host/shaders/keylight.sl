/*
 * keylight: a point light with an inverse-square falloff, `intensity` at distance 1.
 */
light keylight(
    float intensity = 1;
    color lightcolor = color (1, 0.95, 0.85);
    point from = point "shader" (0, 0, 0);)
{
    illuminate(from) {
        Cl = intensity * lightcolor / (L . L);
    }
}
