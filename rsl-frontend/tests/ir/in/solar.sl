/* Distant lights: solar with an axis and an angle, and solar() over every direction. */
light solar_forms(float intensity = 1; color lightcolor = 1; float all = 0)
{
    if (all != 0) {
        solar() {
            Cl = intensity * lightcolor * 0.5;
        }
    } else {
        solar(vector "shader" (0, 0, 1), 0) {
            Cl = intensity * lightcolor;
        }
    }
}
