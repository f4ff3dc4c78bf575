/*
 * solar_all: a light using solar() with no arguments: light from all directions at
 * infinity (a renderer may treat it as light along the incoming direction).
 * Exercises: `solar()` with an empty argument list.
 * Expected: Cl = (0.25, 0.25, 0.25).
 */
light solar_all(float intensity = 0.25;)
{
    solar() {
        Cl = intensity;
    }
}
