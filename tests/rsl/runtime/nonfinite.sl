/* Non-finite values in arithmetic and in shadeops: the IEEE results and the documented
 * limits (rsl-runtime ops::math, ops::geometry, ops::noise). s is 0 on the test grid's first
 * column, so the divisions by s are divisions by zero there. */
surface nonfinite(output varying float quot = 0; output varying float nanv = 0;
                  output varying float nrm = 0; output varying float nz = 0;
                  output varying float sq = 0; output varying float lg = 0;
                  output varying float pw = 0; output varying float pwz = 0;
                  output uniform float cdiv = 0;)
{
    float zero = s * 0;
    float inf = 1 / zero;
    quot = 1 / s;
    nanv = inf - inf;
    vector nv = normalize(vector(zero, zero, zero));
    nrm = xcomp(nv) + ycomp(nv) + zcomp(nv);
    nz = noise(nanv);
    sq = sqrt(-1 - s);
    lg = log(zero);
    pw = pow(-2 - s * 0, 0.5);
    pwz = pow(zero, -1);
    cdiv = 1 / 0;
    Ci = color(quot, nanv, inf);
    Oi = 1;
}
