// expect: error 3:2 unknown preprocessor directive #frobnicate
// unknown_directive: a directive name the preprocessor does not know, outside any skipped block.
#frobnicate on

surface unknown_directive()
{
    Ci = Cs;
    Oi = Os;
}
