/*
 * ambientlight: the standard ambient light. It has no illuminate or solar statement, so it
 * contributes to ambient() only and is skipped by illuminance loops.
 * Exercises: a light shader that only sets Cl.
 */
light ambientlight(
    float intensity = 1;
    color lightcolor = 1;)
{
    Cl = intensity * lightcolor;
}
