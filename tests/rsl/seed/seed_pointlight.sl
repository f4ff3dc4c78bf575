/*
 * seed_pointlight: the seed's point light (its Listing 6.2), unchanged but for the name
 * (the seed calls it `pointlight`, which is the standard shader of that name in
 * shaders/). Same code as shaders/simplepointlight.sl.
 * Exercises: illuminate at `point "shader" 0`, the inverse-square law with L.L.
 * Expected with shader space = current and Ps = (u, v, 1): Cl = 1 / (u*u + v*v + 1).
 * Fixes against the seed: only the name.
 */
light seed_pointlight( float intensity = 1 ; color lightcolor = 1 )
{
    illuminate( point "shader" 0 )
    {
        Cl = intensity * lightcolor / (L.L);
    }
}
