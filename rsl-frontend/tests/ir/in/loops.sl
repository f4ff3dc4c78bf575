/* for with a uniform counter, while with a varying condition, nested loops with break 2 and
   continue under uniform conditions, a varying break (the loop runs on for the other
   points, so its counter must be varying), and a loop condition that calls a function
   (tested at the top of the body). */
float below(float x, float limit) { return x < limit ? 1 : 0; }

surface loops(float count = 4)
{
    uniform float i;
    float sum = 0;
    for (i = 0; i < count; i += 1) {
        sum += i;
    }
    float x = u;
    while (x < 1) {
        x += 0.25;
    }
    uniform float j, k;
    for (j = 0; j < 3; j += 1) {
        for (k = 0; k < 3; k += 1) {
            if (k == j)
                continue;
            if (count > 10)
                break 2;
            sum += 1;
        }
    }
    float n;
    for (n = 0; n < 8; n += 1) {
        if (float noise(P * n) > 0.7)
            break;
    }
    float y = 0;
    while (below(y, 2) != 0)
        y += 1;
    Ci = sum + x + y + n;
    Oi = 1;
}
