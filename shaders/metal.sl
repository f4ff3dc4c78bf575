/*
 * metal: the standard metallic surface: ambient light plus a specular highlight, both
 * tinted by the surface colour (no diffuse term).
 * Exercises: specular() with the view vector V = -normalize(I).
 */
surface metal(
    float Ka = 1;
    float Ks = 1;
    float roughness = 0.1;)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);

    Oi = Os;
    Ci = Os * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness));
}
