// expect: error 5:13 unexpected character `@`
// stray_at: a character that is not part of RSL in the middle of an expression.
surface stray_at()
{
    Ci = Cs @ Os;
    Oi = Os;
}
