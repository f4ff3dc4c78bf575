/*
 * matte: the standard Lambertian surface, ambient plus diffuse light.
 * Exercises: faceforward/normalize, ambient(), diffuse(), parameter defaults.
 */
surface matte(
    float Ka = 1;
    float Kd = 1;)
{
    normal Nf = faceforward(normalize(N), I);

    Oi = Os;
    Ci = Os * Cs * (Ka * ambient() + Kd * diffuse(Nf));
}
