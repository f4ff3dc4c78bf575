/*
 * seed_gather_samplepattern: the seed's "samplepattern" gather (its Listing 6.4): the loop
 * traces nothing itself and only hands out each sample ray's origin and direction, which
 * the body uses to measure transmission over a fixed distance.
 * Exercises: gather with the "samplepattern" category, "ray:direction" and "ray:origin"
 * outputs, transmission(), `/=` on a color by a uniform float.
 * Fixes against the seed: none in the code; it is wrapped in a surface that shows the
 * result.
 */
surface seed_gather_samplepattern()
{
    color trans = 0;
    uniform float num_samples = 20;
    uniform float max_dist = 10;
    point ray_origin = 0;
    vector ray_direction = 0;

    gather("samplepattern", P, N, PI/2, num_samples,
           "ray:direction", ray_direction,
           "ray:origin", ray_origin)
    {
        vector normalized_ray_dir = normalize(ray_direction);
        trans += transmission(ray_origin, ray_origin + normalized_ray_dir * max_dist);
    }
    trans /= num_samples;

    Ci = trans;
    Oi = 1;
}
