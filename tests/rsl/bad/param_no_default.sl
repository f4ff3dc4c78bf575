// expect: error 3:46 shader parameter `Kd` has no default value
// param_no_default: a shader parameter without a default (every shader parameter needs one); the caret is at its name.
surface param_no_default(float Ka = 1; float Kd;)
{
    Ci = Cs * (Ka + Kd);
    Oi = Os;
}
