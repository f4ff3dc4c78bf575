// expect: error 6:11 `x` is already declared in this scope
// duplicate_local: the same name declared twice in one block; the caret is at the second name.
surface duplicate_local()
{
    float x = 1;
    float x = 2;
    Ci = x;
    Oi = Os;
}
