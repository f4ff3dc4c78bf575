// expect: error 8:1 unexpected `}`: nothing is open here
// extra_rbrace: one `}` too many after the end of a shader.
surface extra_rbrace()
{
    Ci = Cs;
    Oi = Os;
}
}
