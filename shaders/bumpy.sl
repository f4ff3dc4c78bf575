/*
 * bumpy: the standard texture-driven displacement. The surface moves along its normal by
 * Km times the first channel of the map at (s, t), and the normal is recomputed. With no
 * map (texturename == "") the surface is left untouched.
 * Exercises: a displacement shader writing P and N, a float-typed texture() lookup,
 * calculatenormal() under a uniform condition.
 */
displacement bumpy(
    float Km = 1;
    string texturename = "";)
{
    if (texturename != "") {
        float amp = Km * float texture(texturename, s, t);
        P += amp * normalize(N);
        N = calculatenormal(P);
    }
}
