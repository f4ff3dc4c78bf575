// expect: error 5:15 `Kd` is not an array and cannot be indexed
// index_non_array: a float parameter used with [ ]; the caret is at its name.
surface index_non_array(float Kd = 0.5;)
{
    float y = Kd[0];
    Ci = y;
    Oi = Os;
}
