/*
 * crlf: a shader whose every line ends in CR LF, as files written on Windows do: the line
 * ends must count as plain newlines everywhere, also at the end of a // comment, of a
 * directive, and after a backslash splice (backslash, CR, LF).
 * Exercises: CRLF line endings in code, comments, strings and preprocessor lines.
 * Expected: Ci = (0.5, 1, 2), Oi = (1, 1, 1).
 */
#define HALF 0.5
#define TWICE(x) \
    ((x) * 2)

surface crlf(float base = 1;) // a comment ending in CR LF
{
    string name = "crlf";
    Ci = color(HALF,
               base,
               TWICE(base));
    Oi = name == "crlf" ? 1 : 0;
}
