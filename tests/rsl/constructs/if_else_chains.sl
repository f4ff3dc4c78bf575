/*
 * if_else_chains: if statements: an else-if chain ending in else, one ending without else,
 * a dangling else (it belongs to the nearest if), an empty statement as a body, blocks as
 * bodies, and a chain with a varying condition.
 * Exercises: if / else if / else, the dangling-else rule.
 * Expected with a = 1, b = 0: dangling = 2 (0 if the else were bound to the outer if);
 * grade(u) = 1, 2, 3, 4 for u in [0,.25), [.25,.5), [.5,.75), [.75,1];
 * on a 4x4 grid (u = 0, 1/3, 2/3, 1): Ci = (2, 1, 0), (2, 2, 0), (2, 3, 0), (2, 4, 0)
 * per column; Oi = (1, 1, 1).
 */
float grade(float x)
{
    float r;
    if (x < 0.25)
        r = 1;
    else if (x < 0.5)
        r = 2;
    else if (x < 0.75)
        r = 3;
    else
        r = 4;
    return r;
}

surface if_else_chains(float a = 1, b = 0;)
{
    float dangling = 0;
    if (a > 0)
        if (b > 0)
            dangling = 1;
        else
            dangling = 2;

    float unmatched = 0;
    if (a > 5) {
        unmatched = 1;
    } else if (a > 4) {
        unmatched = 2;
    }

    if (b > 0)
        ;
    else
        unmatched += 0;

    Ci = color(dangling, grade(u), unmatched);
    Oi = 1;
}
