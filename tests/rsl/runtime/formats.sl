/* Bad printf and format strings, and a bad match() pattern. */
surface formats(output varying float done = 0; output uniform float matched = -1;)
{
    printf("a %q b\n", s);
    printf("missing %f %f\n", s);
    string txt = format("%d%", 5);
    if (txt == "5%")
        done = 1;
    matched = match("([a-z", "abc");
    Ci = 0;
    Oi = 1;
}
