/*
 * seed_gather_occlusion: the seed's ambient occlusion by gather: rays that hit something
 * run the (empty) body, rays that miss run the else branch, so occ counts the misses.
 * Exercises: gather with the "illuminance" category, an empty statement `;` as the body,
 * an else branch, `uniform` declared without a type (read as float; a good compiler warns).
 * Fixes against the seed: `Nf` is declared (the seed's fragment uses it without a
 * declaration). `uniform numSamples = 20;` is kept as written on purpose.
 */
surface seed_gather_occlusion()
{
    normal Nf = faceforward(normalize(N), I);
    float occ = 0;
    uniform numSamples = 20;

    gather("illuminance", P, Nf, PI/2, numSamples)
        ;/* do nothing ... */
    else
        occ += 1;
    occ /= numSamples;

    Ci = occ;
    Oi = 1;
}
