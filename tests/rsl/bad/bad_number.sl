// expect: error 5:15 malformed number `1.5e`: the exponent has no digits
// bad_number: a float literal whose exponent is missing; the caret is at the start of the number.
surface bad_number()
{
    float x = 1.5e;
    Ci = x;
    Oi = Os;
}
