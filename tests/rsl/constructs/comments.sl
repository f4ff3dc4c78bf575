/*
 * comments: block comments over several lines, // line comments, comments between tokens
 * and inside a parameter list, a block comment holding a second comment opener and a "//"
 * (block comments do not nest), a line comment holding a block comment closer, and a
 * statement split around comments.
 * Exercises: comment removal (a block comment counts as one space).
 * Expected: Ci = (3, 4, 1), Oi = (1, 1, 1).
 */
surface comments(
    float a = 1;   // first
    /* second */ float b = 2;)
{
    /* a block comment with /* inside it and // too */
    // a line comment with */ inside it
    float x = a /* between */ + b;     /* 3 */
    float y = 8/*no space*/ / 2;       /* 4 */
    float z = a // the statement goes on
              * 1;                     /* 1 */
    /*
     * several
     * lines
     */
    Ci = color(x, y, z);
    Oi = /**/ 1;
}
