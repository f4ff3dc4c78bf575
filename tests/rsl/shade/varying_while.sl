/* A while loop that runs a different number of times at each point: halve x until x <= 1. */
surface varying_while(output varying float steps = 0; output varying float x = 0;)
{
    x = s * 10;
    while (x > 1) {
        x = x / 2;
        steps += 1;
    }
    Ci = color(x, steps, 0);
    Oi = 1;
}
