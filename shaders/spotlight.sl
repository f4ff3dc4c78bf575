/*
 * spotlight: the standard spot light at `from` aimed at `to`. Inside the cone of half-angle
 * coneangle the light falls off as cos^beamdistribution / distance^2, and across the outer
 * conedeltaangle of the cone it fades to zero with a smoothstep.
 * Exercises: illuminate(position, axis, angle), uniform locals computed from parameters,
 * parameter defaults that call a function (radians), pow and smoothstep.
 */
light spotlight(
    float intensity = 1;
    color lightcolor = 1;
    point from = point "shader" (0, 0, 0);
    point to = point "shader" (0, 0, 1);
    float coneangle = radians(30);
    float conedeltaangle = radians(5);
    float beamdistribution = 2;)
{
    uniform vector A = (to - from) / length(to - from);
    uniform float outer = cos(coneangle);
    uniform float inner = cos(coneangle - conedeltaangle);

    illuminate(from, A, coneangle) {
        float cosangle = (L . A) / length(L);
        float atten = pow(cosangle, beamdistribution) / (L . L);
        atten *= smoothstep(outer, inner, cosangle);
        Cl = atten * intensity * lightcolor;
    }
}
