/* Bad indices: matrix components, NaN and infinite array indices, and a spline call with
 * both an unknown basis and too few knots. */
surface comps(output uniform float mc = -1; output uniform float ms = -1;
              output varying float nanidx = -1; output varying float infidx = -1;
              output varying float both = -1; output varying float colc = -1;)
{
    uniform matrix m = 1;
    mc = comp(m, 4, 0);
    setcomp(m, 0, -1, 5);
    ms = determinant(m);
    float zero = s * 0;
    float a[2] = { 3, 4 };
    nanidx = a[zero / zero];
    infidx = a[1 / zero];
    float two[2] = { 1, 2 };
    both = spline("nobasis", 0.5, two);
    colc = comp(Cs, 3);
    Ci = 0;
    Oi = 1;
}
