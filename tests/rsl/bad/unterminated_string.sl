// expect: error 5:19 unterminated string literal: no closing `"` on this line
// unterminated_string: a string literal that runs to the end of its line; the caret is at its opening quote.
surface unterminated_string()
{
    string name = "never closed;
    Ci = Cs;
    Oi = Os;
}
