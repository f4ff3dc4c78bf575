// expect: error 7:12 argument 1 of setbig is an output parameter and needs a variable, not `1`
// output_arg_not_lvalue: a number passed to an output formal; the caret is at the argument.
void setbig(output float x) { x = 100; }

surface output_arg_not_lvalue()
{
    setbig(1);
    Ci = Cs;
    Oi = Os;
}
