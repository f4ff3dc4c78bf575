/* Locals of masked code: a function with a uniform loop counter called inside a varying if
   and inside illuminance is fine (the counter lives only while the mask holds), and a local
   declared inside the masked code is demoted when it holds one value per grid. */
float octaves(point p; float n) {
    uniform float i;
    float amp = 1, sum = 0;
    for (i = 0; i < n; i += 1) {
        sum += amp * float noise(p * pow(2, i));
        amp *= 0.5;
    }
    return sum;
}

surface masked_locals(float n = 3)
{
    color c = 0;
    if (u > 0.5) {
        float twice = n * 2;
        c = octaves(P, n) * twice;
    }
    illuminance(P) {
        c += Cl * octaves(P, n);
    }
    Ci = c;
    Oi = 1;
}
