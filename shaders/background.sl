/*
 * background: the standard imager that fills the uncovered part of each pixel with a
 * colour and makes the pixel opaque.
 * Exercises: an imager shader writing Ci, Oi and alpha; a parameter named like the shader.
 */
imager background(
    color background = 1;)
{
    Ci += (1 - alpha) * background;
    Oi = 1;
    alpha = 1;
}
