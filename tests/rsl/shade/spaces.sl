/* Points taken to and from named coordinate systems (set with --space). */
surface spaces(output varying point Pw = 0; output varying point Pc = 0;
               output varying point Pu = 0;)
{
    Pw = transform("world", P);
    Pc = transform("myspace", "current", P);
    Pu = transform("nosuchspace", P);
}
