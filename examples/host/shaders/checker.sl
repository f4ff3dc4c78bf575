/*
 * checker: a matte surface in a checkerboard of two colours over (s, t), `freq` squares per
 * unit, lit by diffuse() and ambient().
 */
surface checker(
    float Ka = 1;
    float Kd = 0.8;
    float freq = 8;
    color dark = color (0.1, 0.1, 0.12);
    color light = color (0.9, 0.85, 0.7);)
{
    float cell = mod(floor(s * freq) + floor(t * freq), 2);
    color base = mix(dark, light, cell);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * base * (Ka * ambient() + Kd * diffuse(Nf));
}
