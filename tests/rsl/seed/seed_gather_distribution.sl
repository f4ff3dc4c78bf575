/*
 * seed_gather_distribution: the seed's image based occlusion: the gather rays are
 * distributed like the brightness of an environment map ("distribution" parameter).
 * Exercises: gather with an input name/value pair, a block holding only an empty statement
 * as the body, an else branch, `uniform` without a type (kept from the seed).
 * Fixes against the seed: `Nf` is declared.
 */
surface seed_gather_distribution(string distribution_map = "lightprobe.tdl";)
{
    normal Nf = faceforward(normalize(N), I);
    float occ = 0;
    uniform numSamples = 20;

    gather("illuminance", P, Nf, PI/2, numSamples,
           "distribution", distribution_map)
    {
        ;/* do nothing ... */
    }
    else
        occ += 1;
    occ /= numSamples;

    Ci = occ;
    Oi = 1;
}
