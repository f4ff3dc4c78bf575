/*
 * distantlight: the standard light from infinity, shining along the direction from `from`
 * to `to` (both in shader space by default, so it shines along shader-space +z).
 * Exercises: solar(axis, 0), point parameters with space-qualified defaults.
 */
light distantlight(
    float intensity = 1;
    color lightcolor = 1;
    point from = point "shader" (0, 0, 0);
    point to = point "shader" (0, 0, 1);)
{
    solar(to - from, 0) {
        Cl = intensity * lightcolor;
    }
}
