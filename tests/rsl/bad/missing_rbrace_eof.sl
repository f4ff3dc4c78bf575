// expect: error 6:13 missing `}`: the file ends inside the body of the shader
// missing_rbrace_eof: the shader body is never closed; the file ends right after the last `;` (no final newline).
surface missing_rbrace_eof()
{
    Ci = Cs;
    Oi = Os;