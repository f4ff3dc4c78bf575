// expect: error 6:5 unterminated block comment: this `/*` is never closed
// unterminated_comment: a block comment that runs to the end of the file; the caret is at its `/*`.
surface unterminated_comment()
{
    Ci = Cs;
    /* this comment is never closed
    Oi = Os;
}
