/*
 * solar_axis: a light using solar(axis, angle) with a non-zero angle: light from the
 * directions within `spread` of `direction`; the body is a single statement.
 * Exercises: solar(axis, angle) with a variable axis and angle.
 * Expected: Cl = (1, 0.5, 0.25).
 */
light solar_axis(
    vector direction = vector "shader" (0, 0, 1);
    float spread = 0.1;
    color lightcolor = color(1, 0.5, 0.25);)
{
    solar(direction, spread)
        Cl = lightcolor;
}
