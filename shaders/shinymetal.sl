/*
 * shinymetal: metal plus a mirror reflection looked up in an environment map. The
 * reflection direction is taken to world space before the lookup. With no map
 * (texturename == "") there is no reflection term and the result equals metal's.
 * Exercises: reflect(), vtransform() between named spaces, a color-typed environment()
 * lookup under a uniform condition.
 */
surface shinymetal(
    float Ka = 1;
    float Ks = 1;
    float Kr = 1;
    float roughness = 0.1;
    string texturename = "";)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color reflected = 0;

    if (texturename != "") {
        vector D = vtransform("current", "world", reflect(I, Nf));
        reflected = Kr * color environment(texturename, D);
    }

    Oi = Os;
    Ci = Os * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness) + reflected);
}
