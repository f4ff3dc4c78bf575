// expect: error 7:9 `break` outside of a loop
// break_outside_loop: a break in a shader body with no loop around it.
surface break_outside_loop()
{
    Ci = Cs;
    if (u > 0.5)
        break;
    Oi = Os;
}
