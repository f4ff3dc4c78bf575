// expect: error 7:15 unterminated call of macro ADD: the file ends before its `)`
// macro_unterminated: a function-like macro call whose argument list never closes.
#define ADD(a, b) ((a) + (b))

surface macro_unterminated()
{
    float x = ADD(1, 2;
    Ci = x;
}
