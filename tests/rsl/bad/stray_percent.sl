// expect: error 5:17 unexpected character `%`: RSL has no remainder operator (use mod())
// stray_percent: the C remainder operator, which RSL does not have.
surface stray_percent()
{
    float x = 5 % 2;
    Ci = x;
    Oi = Os;
}
