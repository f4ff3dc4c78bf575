// expect: error 5:11 `if` is a keyword and cannot be used as a variable name
// keyword_as_name: a declaration whose name is a keyword.
surface keyword_as_name()
{
    float if = 1;
    Ci = Cs;
    Oi = Os;
}
