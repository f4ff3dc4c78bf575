/*
 * seed_directionallight: the seed's directional light (its Listing 6.3), renamed (the
 * library copy is shaders/directionallight.sl). It shines toward +z of shader space.
 * Exercises: solar with an axis and an angle of 0.
 * Expected: Cl = (1, 1, 1) at every point; L along +z.
 * Fixes against the seed: only the name.
 */
light seed_directionallight( float intensity = 1 ; color lightcolor = 1 )
{
    solar( vector "shader" (0,0,1), 0 )
    {
        Cl = intensity * lightcolor;
    }
}
