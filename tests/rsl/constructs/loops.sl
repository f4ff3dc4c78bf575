/*
 * loops: for and while loops: a full for header, a for with empty init and step, a for
 * with an empty header ended by break, nested loops, a while with a uniform condition and a
 * while with a varying condition (each point runs its own number of iterations).
 * Exercises: for (init; cond; step), for (; cond; ), for (;;), while, nesting.
 * Expected: full = 0+1+2+3+4 = 10, partial = 3, forever = 5, nested = 3*4 = 12,
 * countdown = 0, steps = number of 0.25 steps to reach u (u = 0, 1/3, 2/3, 1 on a 4x4
 * grid: 0, 2, 3, 4). Ci = (10, 3 + 5, 12), Oi = (steps, countdown, 0).
 */
surface loops()
{
    uniform float i, j;
    uniform float full = 0;
    for (i = 0; i < 5; i += 1)
        full += i;

    uniform float partial = 0;
    i = 0;
    for (; i < 3; ) {
        partial += 1;
        i += 1;
    }

    uniform float forever = 0;
    for (;;) {
        forever += 1;
        if (forever >= 5)
            break;
    }

    uniform float nested = 0;
    for (i = 0; i < 3; i += 1)
        for (j = 0; j < 4; j += 1)
            nested += 1;

    uniform float countdown = 3;
    while (countdown > 0)
        countdown -= 1;

    float x = 0;
    float steps = 0;
    while (x < u) {
        x += 0.25;
        steps += 1;
    }

    Ci = color(full, partial + forever, nested);
    Oi = color(steps, countdown, 0);
}
