/* illuminance with a category, a cone, messages sent to and read from each light, and the
   light cache refresh; L and Cl inside the body are the current light's. */
surface illuminance_messages(float Kd = 1; uniform float intensity = 2)
{
    normal Nf = faceforward(normalize(N), I);
    float cone_angle = -1;
    color sum = 0;
    illuminance("diffuse", P, Nf, PI / 2,
                "send:light:intensity", intensity,
                "light:cone_angle", cone_angle,
                "lightcache", "refresh") {
        sum += Cl * (normalize(L) . Nf) * Kd;
    }
    illuminance(P) {
        sum += Cl * 0.1;
    }
    Ci = sum * Cs;
    Oi = Os;
}
