// expect: error 7:9 cannot assign to the uniform variable `count` under the varying condition `u > 0.5`
// uniform_in_varying_if: a uniform variable written inside an if whose condition is varying; the caret is at the target.
surface uniform_in_varying_if()
{
    uniform float count = 0;
    if (u > 0.5)
        count = 1;
    Ci = count;
    Oi = 1;
}
