// expect: error 5:31 the period of pnoise must be uniform, but `P` is varying
// pnoise_varying_period: a varying value where a uniform argument is required; the caret is at the argument.
surface pnoise_varying_period()
{
    float n = float pnoise(P, P);
    Ci = n;
    Oi = Os;
}
