// An output parameter: set per grid for light:NAME message passing, so no gang form.
light output_param(float intensity = 1; output varying float dist = 0;)
{
    illuminate(point "camera" (0, 0, 0)) {
        dist = length(L);
        Cl = intensity / (L . L);
    }
}
