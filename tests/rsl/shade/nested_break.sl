/*
 * Nested loops whose exits differ per point: a varying `continue` of the inner loop and a
 * varying `break 2` out of both. On a 4x1 grid n = 0, 1, 2, 3.
 */
surface nested_break(output varying float count = 0; output varying float last = 0;)
{
    float n = floor(s * 3 + 0.5);
    float i = 0, j = 0;
    for (i = 0; i < 4; i += 1) {
        for (j = 0; j < 4; j += 1) {
            if (j == n)
                continue;
            if (i + j > n + 2)
                break 2;
            count += 1;
        }
    }
    last = i * 10 + j;
}
