/* Bad spline knot counts and an unknown basis. */
surface splines(output varying float few = 0; output varying float extra = 0;
                output varying float basis = 0;)
{
    float three[3] = { 1, 2, 3 };
    few = spline(0.5, three);
    extra = spline("bezier", 0.5, 0, 0, 6, 6, 9);
    basis = spline("nobasis", 0.5, 0, 1, 2, 3);
    Ci = 0;
    Oi = 1;
}
