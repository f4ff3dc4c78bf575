/* A displacement whose P becomes non-finite (P / 0); N stays finite. */
displacement nonfinite_displacement()
{
    P = P / (s * 0);
    N = normalize(N);
}
