/*
 * gather_forms: the gather statement with and without an else branch, with a single
 * statement or a block as body, with input parameters ("maxdist", "bias") and output
 * parameters ("surface:Ci", "ray:length", "ray:direction"), and with an empty body.
 * Exercises: gather(category, P, dir, angle, samples [, "name", value]...) stmt [else stmt].
 * Expected under rslc shade, where no ray hits anything: hits = 0, misses = 8, so
 * Ci = (0, 0, 0) and Oi = (8, 0, 0) / 8 = (1, 0, 0).
 */
surface gather_forms()
{
    normal Nf = faceforward(normalize(N), I);
    color hitcolor = 0, sum = 0;
    float hitlength = 0, hits = 0, misses = 0;
    vector raydir = 0;

    gather("illuminance", P, Nf, PI/4, 8,
           "maxdist", 100, "bias", 0.01,
           "surface:Ci", hitcolor, "ray:length", hitlength) {
        sum += hitcolor;
        hits += 1;
    } else {
        misses += 1;
    }

    gather("illuminance", P, Nf, 0, 1)
        hits += 0;

    gather("samplepattern", P, Nf, PI/2, 4, "ray:direction", raydir) {
    }

    Ci = sum * 0 + hits;
    Oi = color(misses, 0, 0) / 8;
}
