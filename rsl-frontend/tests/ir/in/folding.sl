/* Constant folding of uniform expressions with literal inputs: arithmetic, comparisons,
   conversions, constructors and pure math builtins; varying ones and calls with run-time
   behaviour (noise, division by zero) are kept. */
surface folding(float a = sin(radians(30)) * 4 + 1;
                float b = pow(2, 10) - max(1, 3, 2);
                float c = clamp(mix(0, 10, 0.25), 0, 2);
                float d = (3 < 4) ? 10 : 20;
                color e = color(1, 2, 3) * 2;
                float f = mod(-1, 3) + floor(-1.5);
                float g = float noise(0.5);
                float h = 1 / 0)
{
    float x = 2 * 3 + 1;
    float y = s * (2 * 3);
    Ci = color(a, b, c) + e + d + f + g + h + x + y;
    Oi = 1;
}
