// expect: error 3:45 shader parameter `Kd` is declared twice
// duplicate_param: two shader parameters with the same name; the caret is at the second.
surface duplicate_param(float Kd = 1; float Kd = 2;)
{
    Ci = Cs * Kd;
    Oi = Os;
}
