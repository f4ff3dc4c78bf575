/* Bad printf and format strings. */
surface formats(output varying float done = 0;)
{
    printf("a %q b\n", s);
    printf("missing %f %f\n", s);
    string txt = format("%d%", 5);
    if (txt == "5%")
        done = 1;
    Ci = 0;
    Oi = 1;
}
