// expect: error 8:19 `break 2` but only 1 loop encloses it
// break_too_deep: a loop level larger than the number of enclosing loops; the caret is at the level.
surface break_too_deep()
{
    uniform float i;
    for (i = 0; i < 3; i += 1) {
        if (i == 1)
            break 2;
    }
    Ci = i;
    Oi = Os;
}
