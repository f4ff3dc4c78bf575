// diffuse and specular of the same normal in one statement: one pass over the lights.
surface same_normal(float roughness = 0.2;)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = diffuse(Nf) + specular(Nf, -normalize(I), roughness);
}
