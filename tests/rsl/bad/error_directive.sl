// expect: error 4:1 #error: this shader needs BMRT
// error_directive: an #error directive in a branch that is taken; the caret is at its `#`.
#ifndef BMRT
#error this shader needs BMRT
#endif

surface error_directive()
{
    Ci = Cs;
    Oi = Os;
}
