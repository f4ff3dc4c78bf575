/* Unknown coordinate systems (identity) and colour spaces (colour unchanged). */
surface unknown_spaces(output varying point tp = 0; output varying point lit = 0;
                       output varying color cc = 0; output varying color cl = 0;)
{
    tp = transform("nowhere", P);
    lit = point "elsewhere" (1, 2, 3);
    cc = ctransform("nospace", "rgb", Cs * s);
    cl = color "nocolour" (0.25, 0.5, 0.75);
    Ci = 0;
    Oi = 1;
}
