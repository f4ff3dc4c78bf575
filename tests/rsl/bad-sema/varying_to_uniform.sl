// expect: error 6:9 cannot assign a varying value to the uniform variable `x`
// varying_to_uniform: a varying expression assigned to a uniform local; the caret is at the value.
surface varying_to_uniform()
{
    uniform float x = 0;
    x = u * 2;
    Ci = x;
    Oi = 1;
}
