/*
 * seed_loops: the seed's classical loops (section 6.1.5.2): a for loop with a uniform
 * counter declared before the loop, a while loop, and break/continue without a level.
 * Exercises: for, while, break, continue, a uniform loop counter.
 * Expected with count = 4: sum = 0+1+2+3 = 6; the while loop ends with j = 10; the third
 * loop adds 1, 3 and stops at 5 (break), so odd = 4. Ci = (6, 10, 4), Oi = (1, 1, 1).
 * Fixes against the seed: `count` is a shader parameter (the seed leaves it undeclared);
 * the seed's general form says `if(...;...;...)` where it means `for`.
 */
surface seed_loops(float count = 4;)
{
    uniform float i;
    uniform float sum = 0;
    for (i = 0; i < count; i += 1)
    {
        sum += i;
    }

    uniform float j = 0;
    while (j < 10)
    {
        j = j + 1;
    }

    uniform float odd = 0;
    for (i = 0; i < 100; i += 1) {
        if (i == 5)
            break;
        if (i == 0 || i == 2 || i == 4)
            continue;
        odd += i;
    }

    Ci = color(sum, j, odd);
    Oi = 1;
}
