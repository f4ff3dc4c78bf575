/*
 * mandel: the benchmark's varying while loop: the Mandelbrot iteration z = z^2 + c, with c
 * mapped from (s, t), run per point until |z| >= 2 or `maxiter` (64) steps; the colour is the
 * fraction of steps taken.
 */
surface mandel(
    float maxiter = 64;
    float scale = 3;
    float xmin = -2.25;
    float ymin = -1.5;)
{
    float cr = xmin + s * scale;
    float ci = ymin + t * scale;
    float zr = 0;
    float zi = 0;
    float n = 0;
    while (n < maxiter && zr * zr + zi * zi < 4) {
        float zr2 = zr * zr - zi * zi + cr;
        zi = 2 * zr * zi + ci;
        zr = zr2;
        n += 1;
    }
    Oi = Os;
    Ci = Os * color(n / maxiter);
}
