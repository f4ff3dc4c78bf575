// expect: error 6:12 function `reset` returns void: `return` cannot have a value
// return_value_in_void: a void function returning a value; the caret is at the value.
void reset(output float x)
{
    x = 0;
    return 1;
}

surface return_value_in_void()
{
    float y = 2;
    reset(y);
    Ci = y;
    Oi = Os;
}
