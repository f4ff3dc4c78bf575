// expect: error 6:9 a string cannot be used as a condition
// string_condition: a string literal as the condition of an if.
surface string_condition()
{
    Ci = 0;
    if ("abc")
        Ci = 1;
    Oi = Os;
}
