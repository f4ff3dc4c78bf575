// expect: error 6:8 expected `(` after `if`, found `u`
// if_missing_lparen: an if condition without its opening parenthesis.
surface if_missing_lparen()
{
    Ci = Cs;
    if u > 0.5)
        Ci = 0;
    Oi = Os;
}
