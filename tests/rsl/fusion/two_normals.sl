// diffuse and specular of different normals, and in different statements: no fusion.
surface two_normals(float roughness = 0.2;)
{
    normal Nf = faceforward(normalize(N), I);
    normal Nb = -Nf;
    color d = diffuse(Nf) + specular(Nb, -normalize(I), roughness);
    Ci = d + specular(Nf, -normalize(I), roughness);
    Oi = diffuse(Nf);
}
