/*
 * break_continue_levels: break and continue with and without a loop level: `continue 2`
 * and `break 2` on uniform loops, `break 1` and `continue 1` (the same as no level), and
 * `break 2` out of a while nested in a for, under a varying condition.
 * Exercises: break, continue, break N, continue N; `continue` in a for runs its step.
 * Expected: hits = 3 (each outer pass counts j = 0, then `continue 2`), found = 13
 * (iterations before i*j == 6 at i = 2, j = 3), ones = 2 (i = 1 skipped by continue 1, loop
 * left at i = 3 by break 1): Ci = (3, 13, 2).
 * vcount per point: the inner loop stops both loops once k > 4u, so on a 4x4 grid
 * (u = 0, 1/3, 2/3, 1) vcount = 0, 1, 2, 16: Oi = (vcount, 0, 0).
 */
surface break_continue_levels()
{
    uniform float i, j;

    uniform float hits = 0;
    for (i = 0; i < 3; i += 1) {
        for (j = 0; j < 3; j += 1) {
            if (j == 1)
                continue 2;
            hits += 1;
        }
        hits += 100;       /* never reached */
    }

    uniform float found = 0;
    for (i = 0; i < 5; i += 1) {
        for (j = 0; j < 5; j += 1) {
            if (i * j == 6)
                break 2;
            found += 1;
        }
    }

    uniform float ones = 0;
    for (i = 0; i < 10; i += 1) {
        if (i == 1)
            continue 1;
        if (i == 3)
            break 1;
        ones += 1;
    }

    float vcount = 0;
    for (i = 0; i < 4; i += 1) {
        float k = 0;
        while (k < 4) {
            k += 1;
            if (k > u * 4)
                break 2;
            vcount += 1;
        }
    }

    Ci = color(hits, found, ones);
    Oi = color(vcount, 0, 0);
}
