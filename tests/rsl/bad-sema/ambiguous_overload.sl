// expect: error 8:15 ambiguous call of pick: both pick(point, vector) and pick(vector, point) match (point, point) equally well
// ambiguous_overload: a call that two overloads match equally well, each needing one conversion.
float pick(point a; vector b) { return 1; }
float pick(vector a; point b) { return 2; }

surface ambiguous_overload()
{
    float x = pick(P, P);
    Ci = x;
    Oi = Os;
}
