// expect: error 3:9 expected the shader's name after `surface`, found `(`
// empty_shader_name: a shader definition without a name.
surface ()
{
    Ci = Cs;
    Oi = Os;
}
