/*
 * illuminance_forms: every form of the illuminance statement: position only; position,
 * axis and angle; each of those with a category; with message passing pairs (send and
 * receive) after both argument forms; a single statement as the body; lightsource()
 * queried inside the body.
 * Exercises: illuminance([category,] P [, axis, angle] [, "name", value]...) and the
 * variables L and Cl in its body.
 * Expected with no lights: Ci = (0, 0, 0), Oi = (1, 1, 1).
 */
surface illuminance_forms()
{
    normal Nf = faceforward(normalize(N), I);
    color total = 0;

    illuminance(P) {
        total += Cl * 0.1;
    }

    illuminance(P, Nf, PI/2) {
        total += Cl * (normalize(L) . Nf);
    }

    illuminance("specular", P)
        total += Cl * 0.01;

    illuminance("-environment", P, Nf, PI/2) {
        float nonspec = 0;
        lightsource("__nonspecular", nonspec);
        total += Cl * (1 - nonspec) * 0.01;
    }

    uniform float boost = 2;
    float cone = -1;
    string cat = "";
    illuminance(P, "send:light:intensity", boost, "light:coneangle", cone) {
        total += Cl * 0.001;
    }

    illuminance("key|fill", P, Nf, PI, "light:__category", cat, "lightcache", "refresh") {
        if (cat != "")
            total += Cl * 0.001;
    }

    Ci = total;
    Oi = 1;
}
