// expect: error 5:15 undefined variable `Kdd` (did you mean `Kd`?)
// undefined_variable: a misspelt parameter name.
surface undefined_variable(float Kd = 0.5;)
{
    Ci = Cs * Kdd;
    Oi = Os;
}
