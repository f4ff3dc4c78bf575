// expect: error 6:5 `else` without a matching `if`
// else_without_if: an else that follows a complete statement instead of an if.
surface else_without_if()
{
    Ci = Cs;
    else Ci = 0;
    Oi = Os;
}
