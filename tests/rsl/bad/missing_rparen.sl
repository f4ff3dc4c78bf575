// expect: error 5:22 missing `)`: the `(` before Kd is not closed before the `;`
// missing_rparen: a parenthesized expression without its `)`.
surface missing_rparen(float Kd = 0.5;)
{
    Ci = Cs * (Kd + 1;
    Oi = Os;
}
