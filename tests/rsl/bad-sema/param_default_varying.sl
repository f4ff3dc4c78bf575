// expect: error 3:41 the default of shader parameter `x` must be uniform, but `u` is varying
// param_default_varying: a shader parameter whose default reads a varying global; the caret is at it.
surface param_default_varying(float x = u;)
{
    Ci = x;
    Oi = Os;
}
