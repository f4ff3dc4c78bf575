/*
 * message_passing_light: a light that asks the surface being lit for one of its
 * parameters with surface(), a function named like the shader type keyword, and exposes
 * an output parameter that illuminance loops can read as "light:shadow_done".
 * Exercises: surface(name, var) in a light, an output light parameter.
 * Expected with a surface that has no "Kd": Cl = (1, 1, 1); shadow_done = 1.
 */
light message_passing_light(
    float intensity = 1;
    output float shadow_done = 0;)
{
    float kd = 1;
    surface("Kd", kd);
    illuminate(point "shader" (0, 0, 0)) {
        Cl = intensity * kd;
    }
    shadow_done = 1;
}
