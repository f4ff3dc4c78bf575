/*
 * line_directive: #line, which changes the line number (and file name) that later
 * diagnostics report; in a valid file it changes nothing else.
 * Exercises: #line N, #line N "file".
 * Expected: Ci = (1, 1, 1), Oi = (1, 1, 1).
 */
#line 100
surface line_directive()
{
#line 200 "renamed_for_diagnostics.sl"
    Ci = 1;
    Oi = 1;
}
