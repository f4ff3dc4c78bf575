// expect: error 8:1 #else without #if
// else_directive_without_if: an #else with no open conditional.
surface else_directive_without_if()
{
    Ci = Cs;
    Oi = Os;
}
#else
