/*
 * casts: type names used as prefix casts: to pick the return type of noise, random,
 * cellnoise and texture, to move a variable between spaces, and in expressions where the
 * cast binds tighter than * and +.
 * Exercises: float noise(P), color noise(P), point noise(P), vector noise(P * 2),
 * float noise(P) * 2, color random(), float cellnoise(P), point "world" P,
 * vector "world" N, normal "object" N, color "hsv" Cs, float texture(...).
 * Expected: Ci = (0, 0, 0) (every term cancels or is multiplied by 0) and Oi = (1, 1, 1),
 * whatever the noise values; the texture is missing, which gives a warning, not an error.
 */
surface casts()
{
    float f = float noise(P);
    color c = color noise(P);
    point p = point noise(P);
    vector v = vector noise(P * 2);
    float twice = float noise(P) * 2;
    float plus = float noise(P) + 1;
    float fr = float random();
    color cr = color random();
    float cell = float cellnoise(P);
    point pw = point "world" P;
    vector vw = vector "world" N;
    normal no = normal "object" N;
    color ch = color "hsv" Cs;
    float tx = float texture("missing_grain.tex", s, t);

    Ci = color(twice - 2 * f, plus - f - 1, 0)
         + (c + cr + ch) * 0
         + color(xcomp(p) + xcomp(v) + fr + cell + tx, xcomp(pw), xcomp(vw) + xcomp(no)) * 0;
    Oi = 1;
}
