/* Functions (inlined) that return early at some points and later at others. */
float clampish(float x)
{
    if (x < 0.25)
        return 0;
    if (x > 0.75)
        return 1;
    return x * 2;
}

float firstabove(float x)
{
    float i;
    for (i = 0; i < 10; i += 1) {
        if (i * 0.25 > x)
            return i;
    }
    return -1;
}

surface early_return(output varying float r = 0; output varying float r2 = 0;)
{
    r = clampish(s);
    r2 = firstabove(s * 3);
}
