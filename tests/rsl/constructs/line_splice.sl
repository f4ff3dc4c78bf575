/*
 * line_splice: backslash-newline splices, which join two physical lines into one before
 * anything else happens: in a multi-line #define, between tokens, inside a keyword, inside
 * an identifier, inside a string literal, and at the end of a // comment (which makes the
 * next line part of the comment).
 * Exercises: line splices in every position.
 * Expected: Ci = (2.5, 4, 3), Oi = (1, 1, 1) (the string check holds).
 */
#define BLEND(a, b, t) \
    ((a) * (1 - (t)) + \
     (b) * (t))

surface line_splice()
{
    float x = BLEND(0, 10, \
                    0.25);
    flo\
at y = 4;
    float lo\
ng_name = 3;
    string word = "spl\
iced";
    // a line comment continued by a splice \
       onto this line, which is therefore still part of the comment ( { ;
    Ci = color(x, y, long_name);
    Oi = word == "spliced" ? 1 : 0;
}
