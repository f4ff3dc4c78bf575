// expect: error 5:5 shader parameter `Kd` is read-only (declare it `output` to write it)
// assign_shader_param: an assignment to a shader parameter that is not an output parameter.
surface assign_shader_param(float Kd = 0.5;)
{
    Kd = 2;
    Ci = Cs * Kd;
    Oi = Os;
}
