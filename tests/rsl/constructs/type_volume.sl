/*
 * type_volume: a volume (atmosphere) shader halving the colour coming along the ray.
 * Exercises: the `volume` shader type, reading and writing Ci and Oi.
 * Expected: Ci and Oi halved from their values on entry.
 */
volume type_volume(float keep = 0.5;)
{
    Ci *= keep;
    Oi *= keep;
}
