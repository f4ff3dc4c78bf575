/*
 * seed_specular_model: a co-shader for seed_coshader.sl (not in the seed itself): a class
 * with a public parameter Ks and a public method Specular(roughness) returning the
 * specular light at the shading point. Declare it under the handle "specular_instance".
 * Exercises: a class used as a co-shader, a public method returning a color, a member
 * read through `->` from another shader.
 */
class seed_specular_model(
    float Ks = 0.8;)
{
    public color Specular(float roughness)
    {
        normal Nf = faceforward(normalize(N), I);
        vector V = -normalize(I);
        return Ks * specular(Nf, V, roughness);
    }
}
