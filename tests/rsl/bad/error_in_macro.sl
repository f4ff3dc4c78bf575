// expect: error 7:15 expected an expression after `+` in the expansion of macro BROKEN (the caret is at the invocation)
// error_in_macro: a syntax error inside the text a macro expands to; it is reported where the macro is used.
#define BROKEN (1 + )

surface error_in_macro()
{
    float x = BROKEN;
    Ci = x;
    Oi = Os;
}
