/*
 * fbm: fractional Brownian motion turbulence, the benchmark's noise loop: a uniform loop of
 * `octaves` (6) octaves of signed gradient noise, each at twice the frequency and half the
 * amplitude of the last, summed as absolute values (turbulence).
 */
surface fbm(
    float octaves = 6;
    float lacunarity = 2;
    float gain = 0.5;
    float frequency = 4;)
{
    point PP = P * frequency;
    float sum = 0;
    float amp = 1;
    uniform float i;
    for (i = 0; i < octaves; i += 1) {
        sum += amp * abs(2 * float noise(PP) - 1);
        amp *= gain;
        PP *= lacunarity;
    }
    Oi = Os;
    Ci = Os * Cs * sum;
}
