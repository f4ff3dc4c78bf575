// expect: error 6:9 unexpected character `@` (on the line after a backslash splice)
// splice_position: an error on the second physical line of a spliced line; the caret must be on that physical line.
surface splice_position()
{
    float x = 1 + \
        @2;
    Ci = x;
    Oi = Os;
}
