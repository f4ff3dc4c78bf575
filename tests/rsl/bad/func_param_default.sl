// expect: error 3:23 function parameter `x` cannot have a default value
// func_param_default: a default value on a function parameter (only shader parameters have them); the caret is at the value.
float twice(float x = 1) { return 2 * x; }

surface func_param_default()
{
    Ci = twice(0.5);
    Oi = Os;
}
