/* Uniform demotion: locals declared without a class are varying by default; those that only
   receive uniform values under uniform control become uniform (k, scale, count, acc, j);
   the others stay varying: h (a varying value), m (assigned under a varying condition),
   w (declared varying), kd (message passing can bring a varying value), acc2 (depends on h). */
surface demotion(float freq = 4)
{
    float k = freq * 2;
    float scale = k + 1;
    float h = s * scale;
    float m = 0;
    if (t > 0.5)
        m = 1;
    varying float w = 1;
    float kd = 1;
    surface("Kd", kd);
    float count = 0, acc = 0, acc2 = 0;
    float j;
    for (j = 0; j < 3; j += 1) {
        count += 1;
        acc += j * k;
        acc2 += h;
    }
    Ci = h + m + w + kd + count + acc + acc2;
    Oi = 1;
}
