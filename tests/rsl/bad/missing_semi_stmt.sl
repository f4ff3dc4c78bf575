// expect: error 5:18 missing `;` after the assignment to Ci
// missing_semi_stmt: an expression statement without its `;`; the caret goes just after its last token.
surface missing_semi_stmt()
{
    Ci = Cs * 0.5
    Oi = Os;
}
