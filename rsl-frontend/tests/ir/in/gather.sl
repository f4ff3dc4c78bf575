/* gather: outputs read per ray into variables, an option, and the else branch for misses. */
surface gather_occlusion(float samples = 16)
{
    float occ = 0;
    float dist = 0;
    color hitc = 0;
    gather("illuminance", P, normalize(N), PI / 2, samples,
           "ray:length", dist, "surface:Ci", hitc, "maxdist", 10) {
        occ += 1 / (1 + dist);
    } else {
        occ += 0;
    }
    Ci = (1 - occ / samples) * hitc;
    Oi = 1;
}
