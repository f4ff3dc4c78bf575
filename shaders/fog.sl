/*
 * fog: the standard exponential fog atmosphere. The blend toward `background` is
 * 1 - exp(-length(I) / distance), so a ray of length `distance` is blended by 1 - 1/e.
 * Exercises: a volume shader, a parameter named like a builtin function (distance).
 */
volume fog(
    float distance = 1;
    color background = 0;)
{
    float d = 1 - exp(-length(I) / distance);

    Ci = mix(Ci, background, d);
    Oi = mix(Oi, color(1, 1, 1), d);
}
