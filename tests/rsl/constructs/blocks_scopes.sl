/*
 * blocks_scopes: blocks and scopes: nested blocks, a name declared again in an inner block
 * (it hides the outer one until the block ends), declarations after statements, an empty
 * block, empty statements, and a variable declared inside a loop body (a new one on each
 * pass).
 * Exercises: `{ }` scopes, shadowing, `;` and `{}` as statements.
 * Expected: Ci = (1, 10, 3), Oi = (1, 1, 1).
 */
surface blocks_scopes()
{
    float x = 1;
    {
        float x = 10;
        {
            x += 0;
        }
    }
    ;
    {}
    ;;
    float inner_seen = 0;
    {
        float x = 10;
        inner_seen = x;
    }
    uniform float i;
    float passes = 0;
    for (i = 0; i < 3; i += 1) {
        float fresh = 0;       /* starts at 0 on every pass */
        fresh += 1;
        passes += fresh;
    }
    Ci = color(x, inner_seen, passes);
    Oi = 1;
}
