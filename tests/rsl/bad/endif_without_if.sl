// expect: error 3:2 #endif without #if
// endif_without_if: an #endif with no open conditional.
#endif
surface endif_without_if()
{
    Ci = Cs;
    Oi = Os;
}
