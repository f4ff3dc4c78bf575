/*
 * type_imager: an imager shader that premultiplies the pixel by its coverage and makes it
 * opaque.
 * Exercises: the `imager` shader type, reading and writing Ci and alpha.
 * Expected on the canonical grid (alpha = 1): Ci unchanged, alpha = 1.
 */
imager type_imager()
{
    Ci *= alpha;
    alpha = 1;
}
