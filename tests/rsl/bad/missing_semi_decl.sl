// expect: error 5:16 missing `;` after the declaration of x
// missing_semi_decl: a local declaration without its `;`; the caret goes just after its last token.
surface missing_semi_decl()
{
    float x = 1
    Ci = x;
    Oi = 1;
}
