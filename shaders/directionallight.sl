/*
 * directionallight: the seed chapter's solar light (its Listing 6.3): a light from infinity
 * shining along +z of shader space, aimed with the scene transform.
 * Exercises: solar(axis, angle) on a space-qualified vector.
 */
light directionallight(
    float intensity = 1;
    color lightcolor = 1;)
{
    solar(vector "shader" (0, 0, 1), 0) {
        Cl = intensity * lightcolor;
    }
}
