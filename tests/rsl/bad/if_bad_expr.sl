// expect: error 3:9 invalid #if expression: expected a value after `+`, found `*`
// if_bad_expr: an #if whose expression is missing an operand.
#if 3 + * 4
#define VALUE 1
#endif

surface if_bad_expr()
{
    Ci = Cs;
    Oi = Os;
}
