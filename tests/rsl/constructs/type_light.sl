/*
 * type_light: a light shader without illuminate or solar: an ambient light.
 * Exercises: the `light` shader type with a single assignment to Cl.
 * Expected: Cl = (0.1, 0.1, 0.1).
 */
light type_light(float level = 0.1;)
{
    Cl = level;
}
