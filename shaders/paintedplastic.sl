/*
 * paintedplastic: plastic whose surface colour is multiplied by a texture map read at
 * (s, t). With no map (texturename == "") the colour is Cs and the result equals plastic's.
 * Exercises: a color-typed texture() lookup under a uniform condition.
 */
surface paintedplastic(
    float Ka = 1;
    float Kd = 0.5;
    float Ks = 0.5;
    float roughness = 0.1;
    color specularcolor = color "rgb" (1, 1, 1);
    string texturename = "";)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color Ct = Cs;

    if (texturename != "")
        Ct *= color texture(texturename, s, t);

    Oi = Os;
    Ci = Os * (Ct * (Ka * ambient() + Kd * diffuse(Nf))
               + specularcolor * Ks * specular(Nf, V, roughness));
}
