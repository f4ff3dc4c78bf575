// expect: error 6:19 `+` is not defined for matrices
// matrix_plus: two matrices added (only * and / are defined on matrices); the caret is at the operator.
surface matrix_plus()
{
    matrix m1 = 1, m2 = 2;
    matrix m = m1 + m2;
    Ci = comp(m, 0, 0);
    Oi = Os;
}
