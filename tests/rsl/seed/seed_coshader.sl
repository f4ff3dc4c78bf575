/*
 * seed_coshader: the seed's co-shader example (section 6.1.2.6). It looks up the co-shader
 * declared under the handle "specular_instance" (seed_specular_model.sl fits), adds the
 * result of its Specular() method, and reads its member Ks, once with getvar() and once with
 * the arrow operator. Without such a co-shader the handle is null and only the base colour
 * is left.
 * Exercises: the `shader` type, getshader(), `!= null`, `->` method call, getvar() with and
 * without its output argument, `->` member read.
 * Fixes against the seed: the seed multiplies by a shader parameter Ks and then declares a
 * local float Ks; here the parameter is `specular_scale` so the local does not redeclare it.
 */
surface seed_coshader(
    float specular_scale = 0.5;
    float roughness = 0.1;)
{
    Oi = Os;
    Ci = Cs * 0.25;

    shader specular_component = getshader("specular_instance");
    if (specular_component != null)
        Ci += specular_component->Specular(roughness) * specular_scale;

    /* has_Ks is 0 when the co-shader declares no Ks; the output argument may be left out
       to test for the member only */
    float Ks = 0;
    float has_Ks = getvar(specular_component, "Ks", Ks);
    float has_Kd = getvar(specular_component, "Kd");

    if (has_Ks != 0) {
        Ks = specular_component->Ks;
        Ci *= 1 + Ks * has_Kd;
    }
}
