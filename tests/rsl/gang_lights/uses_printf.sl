// printf in the loop: its output goes through the shading context.
light uses_printf(float intensity = 1;)
{
    illuminate(point "camera" (0, 0, 0)) {
        printf("%f\n", intensity);
        Cl = intensity;
    }
}
