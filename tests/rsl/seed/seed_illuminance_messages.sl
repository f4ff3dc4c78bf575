/*
 * seed_illuminance_messages: the seed's message passing examples for illuminance: sending
 * a value to each light's parameter before it runs ("send:light:"), reading a light's
 * parameter back ("light:"), both in one loop, and forcing the lights to be evaluated again
 * ("lightcache", "refresh").
 * Exercises: illuminance with position, axis and angle followed by name/value pairs.
 * Fixes against the seed: the seed writes `...` for the axis and angle; here they are
 * Nf and PI/2. The two loops that declare `cone_angle` in the seed share one variable here.
 */
surface seed_illuminance_messages()
{
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = 0;

    /* forward: the light's intensity parameter is set to 2 (same type, same class) */
    uniform float intensity = 2;
    illuminance(P, Nf, PI/2, "send:light:intensity", intensity)
    {
        Ci += Cl * (normalize(L) . Nf);
    }

    /* backward: a default for lights that have no cone_angle parameter */
    float cone_angle = -1;
    illuminance(P, Nf, PI/2, "light:cone_angle", cone_angle)
    {
        if (cone_angle > 0)
            Ci += 0.1 * Cl;
    }

    /* both directions in one loop */
    illuminance(P, Nf, PI/2, "send:light:intensity", intensity,
                "light:cone_angle", cone_angle)
    {
        Ci += 0.01 * cone_angle * Cl;
    }

    /* flush the light cache so the lights run again */
    illuminance(P, Nf, PI/2, "lightcache", "refresh")
    {
        Ci += 0.5 * Cl * (normalize(L) . Nf);
    }

    Ci *= Os * Cs;
}
