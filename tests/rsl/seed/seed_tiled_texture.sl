/*
 * seed_tiled_texture: the seed's function example (its Listing 6.5): tiled_texture() maps
 * (u, v) into one of num_tiles_x by num_tiles_y tiles, returns the texture there and the
 * tile coordinates through output parameters; a nested function red() is the colour used
 * when no texture name is given, after print_error() has complained.
 * Exercises: a void function, a `;` after the last formal, formals grouped with `,` and
 * `;`, output formals, a function defined inside a function, several return statements,
 * printf with %s, mod(), texture() resolved to color by the return type.
 * Expected with the default "": one "error loading texture ." line per point, Ci = (1,0,0).
 * Fixes against the seed: the output formal `newv` is named new_v, the name the body uses.
 */
void print_error( string tex; )
{ printf( "error loading texture %s.\n", tex ); }

color tiled_texture( string texture_name, float u, v;
                     float num_tiles_x, num_tiles_y;
                     output float new_u, new_v; )
{
    color red() { return color(1,0,0); }

    if( texture_name == "" )
    {
        print_error( texture_name );
        return red();
    }

    /* assuming u & v are in the range [0..1]. */
    new_u = mod(u, 1/num_tiles_x) * num_tiles_x;
    new_v = mod(v, 1/num_tiles_y) * num_tiles_y;
    return texture( texture_name, new_u, new_v );
}

surface seed_tiled_texture(
    string texturename = "";
    float tiles_x = 4, tiles_y = 2;)
{
    float tile_s = 0, tile_t = 0;
    Ci = tiled_texture(texturename, s, t, tiles_x, tiles_y, tile_s, tile_t);
    Oi = 1;
}
