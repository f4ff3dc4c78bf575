/* Loops that never end: a uniform one, and a varying one that takes a derivative (so it runs
 * over the whole grid at once rather than gang by gang). Both stop at the loop cap. */
surface endless_grid_loop(output varying float n = 0; output uniform float un = 0;)
{
    uniform float j = 0;
    while (j >= 0) {
        j += 1;
        if (j > 2000000)
            j = 0;
    }
    un = j;
    float i = 0;
    float x = s;
    while (s >= 0) {
        i += 1;
        x += Du(x) * 0;
    }
    n = i;
    Ci = 0;
    Oi = 1;
}
