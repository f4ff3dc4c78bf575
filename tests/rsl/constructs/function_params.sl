/*
 * function_params: function parameter lists: `;` between formals, `,` between formals of
 * one group and between groups, a trailing `;`, no formals, output formals (also two in
 * one group), uniform and varying formals, an unsized array formal, a string formal, and a
 * void function that returns its result through an output.
 * Exercises: every form of function formals; passing variables to output formals.
 * Expected: f_semicolons(1, 2) = 3, f_commas(5, 2) = 3, f_mixed(2, 3, ...) = 5 with
 * sum = 5 and product = 6, f_no_params() = 7, f_classes(2, 0.5) = 1,
 * f_array({1, 2, 3}) = 6, f_string("ab") = 1, f_void_outputs gives 0.5.
 * Ci = (3 + 3, 5 + 5 + 6, 7 + 1 + 6 + 1) = (6, 16, 15), Oi = (0.5, 0.5, 0.5).
 */
float f_semicolons(float a; float b;) { return a + b; }
float f_commas(float a, float b) { return a - b; }
float f_mixed(float a, b; color c; output float sum, product)
{
    sum = a + b;
    product = a * b;
    return comp(c, 1);
}
float f_no_params() { return 7; }
float f_classes(uniform float a; varying float b) { return a * b; }
float f_array(float values[])
{
    uniform float i;
    float total = 0;
    for (i = 0; i < arraylength(values); i += 1)
        total += values[i];
    return total;
}
float f_string(string name) { return name == "ab" ? 1 : 0; }
void f_void_outputs(output color result; float k;) { result = k; }

surface function_params()
{
    float sum = 0, product = 0;
    float three[3] = { 1, 2, 3 };
    color half = 0;

    float m = f_mixed(2, 3, color(0, 5, 0), sum, product);
    f_void_outputs(half, 0.5);

    Ci = color(f_semicolons(1, 2) + f_commas(5, 2),
               m + sum + product,
               f_no_params() + f_classes(2, 0.5) + f_array(three) + f_string("a" "b"));
    Oi = half;
}
