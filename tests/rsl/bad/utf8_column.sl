// expect: error 5:41 unexpected character `@` (the column counts characters, not bytes)
// utf8_column: a stray character after non-ASCII text on the same line; each of é, è and ü counts as one column.
surface utf8_column()
{
    string s = "été, crème, über"; Ci = @Cs;
    Oi = Os;
}
