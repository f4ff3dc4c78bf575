// expect: error 5:10 `later` is used before it is declared
// use_before_declaration: a local read on the line before its declaration.
surface use_before_declaration()
{
    Ci = later;
    float later = 1;
    Oi = Os;
}
