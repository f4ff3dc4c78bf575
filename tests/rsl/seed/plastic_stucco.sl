/*
 * plastic_stucco: the seed chapter's shader object (its Listing 6.1), typed in again. The
 * displacement method stores the bump magnitude in a member variable and the surface
 * method reads it back, darkening the dips toward dip_color.
 * Exercises: `class` with a parameter list (no trailing `;` before `)`), a varying member
 * with an initializer, two public methods whose output parameters shadow the globals
 * P, N, Ci and Oi, noise resolved to float from pow's argument slot, `*=` on colors, mix().
 * Fixes against the seed: none needed.
 */
class plastic_stucco(
    float Ks = .5;
    float Kd = .5;
    float Ka = 1;
    float roughness = .1;
    color specularcolor = 1;
    float Km = 0.05;
    float power = 5;
    float frequency = 10;
    color dip_color = color(.7, .0, .2) )
{
    varying float magnitude = 0;

    public void displacement(output point P; output normal N)
    {
        /* the bump height, normalized, kept in the member for surface() */
        point PP = transform("shader", P);
        magnitude = pow(noise(PP * frequency), power);
        P += Km * magnitude * normalize(N);
        N = calculatenormal(P);
    }

    public void surface(output color Ci, Oi)
    {
        normal Nf = faceforward(normalize(N), I);
        vector V = -normalize(I);
        color specular_component = specularcolor * Ks * specular(Nf, V, roughness);
        color diffuse_component = Kd * diffuse(Nf);

        /* less highlight in the dips */
        specular_component *= (1 - magnitude) * (1 - magnitude);

        Oi = Os;
        Ci = (Cs * (Ka * ambient() + diffuse_component) + specular_component);
        Ci = mix(dip_color * diffuse_component, Ci, 1 - magnitude);
        Ci *= Oi;
    }
}
