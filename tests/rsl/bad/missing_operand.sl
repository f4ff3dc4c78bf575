// expect: error 6:13 expected an expression after `+`, found `;`
// missing_operand: a binary operator without its right operand.
surface missing_operand()
{
    float x = 0;
    x = 1 + ;
    Ci = x;
    Oi = Os;
}
