// expect: error 5:18 unexpected `)`: no `(` is open
// extra_rparen: one `)` too many at the end of an expression.
surface extra_rparen()
{
    Ci = Cs * 0.5);
    Oi = Os;
}
