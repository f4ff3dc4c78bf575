// expect: error 8:2 #else without #if
// else_directive_without_if: an #else with no open conditional.
surface else_directive_without_if()
{
    Ci = Cs;
    Oi = Os;
}
#else
