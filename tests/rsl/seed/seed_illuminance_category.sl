/*
 * seed_illuminance_category: the seed's light category example: an illuminance loop over
 * the lights in category "specular" that are not also in category "crowd".
 * Exercises: illuminance with a category expression using `&` and `-`, L and Cl inside the
 * loop body.
 * Fixes against the seed: the seed's body is only a comment; here it sums a
 * Lambertian term.
 */
surface seed_illuminance_category()
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 0;
    illuminance("specular&-crowd", P)
    {
        /* every light in "specular" but not in "crowd" */
        Ci += Cl * max(0, normalize(L) . Nf);
    }
    Ci *= Cs * Os;
    Oi = Os;
}
