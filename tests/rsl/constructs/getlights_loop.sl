/*
 * getlights_loop: a lighting method that loops over the active lights itself: an array of
 * shader handles from getlights(), its length, and a call of each light's light() method
 * with output arguments; also the category form of getlights().
 * Exercises: `shader lights[] = getlights()`, arraylength() of a shader array,
 * `lights[i]->light(L, Cl)`, getlights("category", name).
 * Expected with no lights: Ci = (0, 0, 0), Oi = Os. With class_light (intensity 1) at the
 * origin: Ci = Kd * Cs * (L.N term) where L is the normalized direction to the light.
 */
class getlights_loop(float Kd = 1; string keycategory = "key";)
{
    public void lighting(output color Ci, Oi)
    {
        normal Nf = faceforward(normalize(N), I);
        shader lights[] = getlights();
        shader keys[] = getlights("category", keycategory);
        uniform float nlights = arraylength(lights);
        uniform float i;
        color total = 0;

        for (i = 0; i < nlights; i += 1) {
            vector L = 0;
            color Cl = 0;
            lights[i]->light(L, Cl);
            /* L points from the light toward the surface */
            total += Cl * max(0, normalize(-L) . Nf);
        }

        Ci = Kd * Cs * total * (arraylength(keys) >= 0 ? 1 : 0);
        Oi = Os;
    }
}
