// expect: error 8:22 extern `nothere`: no enclosing scope declares it
// extern_unknown: an extern declaration in a nested function naming a variable that does not exist; the caret is at the name.
surface extern_unknown()
{
    float scale = 2;
    float apply(float x)
    {
        extern float nothere;
        return x * nothere;
    }
    Ci = apply(scale);
    Oi = Os;
}
