// expect: error 8:19 `break 0`: the loop level must be at least 1
// break_zero: break with a level of 0; the caret is at the level.
surface break_zero()
{
    uniform float i;
    for (i = 0; i < 4; i += 1) {
        if (i == 2)
            break 0;
    }
    Ci = i;
    Oi = Os;
}
