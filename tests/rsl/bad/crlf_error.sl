// expect: error 6:10 unexpected character `@` (in a file with CR LF line ends)
// crlf_error: a stray character in a file whose lines end in CR LF; CR LF is one line end and CR is not a column.
surface crlf_error()
{
    Ci = Cs;
    Oi = @Os;
}
