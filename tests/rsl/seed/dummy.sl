/*
 * dummy: the seed's shader parameter list example (section 6.1.4.1): a group of two floats
 * with defaults and an output color parameter, which a renderer can send to a display
 * driver.
 * Exercises: `,` inside a parameter group, `;` between groups and after the last one, an
 * `output` shader parameter named like a builtin function (specular).
 * Expected with the defaults: specular = (0.5, 0.5, 0.5), Ci = Cs * 0.5, Oi = Os.
 * Fixes against the seed: the seed's body is the placeholder text "shader body".
 */
surface dummy(
    float intensity = 1, amplitude = 0.5;
    output color specular = 0; )
{
    specular = intensity * amplitude;
    Ci = Cs * specular;
    Oi = Os;
}
