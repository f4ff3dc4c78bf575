// expect: error 3:2 unterminated #if: no #endif before the end of the file
// if_unterminated: an #if that is never closed; the caret is at the `#` of the #if.
#if 1
surface if_unterminated()
{
    Ci = Cs;
    Oi = Os;
}
