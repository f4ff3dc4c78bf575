/*
 * arrow_members_methods: the arrow operator on a co-shader handle: a method call with an
 * output argument, a method call used as a value, a parameter read and a member read; the
 * handle starts as null and is tested against null.
 * Exercises: `shader h = null`, getshader(), hasmethod(), `h->method(args)`, `h->member`,
 * `== null`, `!= null`.
 * Expected with arrow_helper declared under "helper": Ci = (2, 1, 0.5) * 0.5 * 2 + 0.25
 * = (2.25, 1.25, 0.75), Oi = (1, 1, 1). Without it: Ci = Cs * 0.5, Oi = (1, 1, 1).
 */
surface arrow_members_methods(string handle = "helper";)
{
    shader h = null;
    if (h == null)
        h = getshader(handle);

    Ci = Cs;
    if (h != null) {
        if (hasmethod(h, "tint") != 0) {
            color tinted = 0;
            h->tint(Cs * 2, tinted);
            Ci = tinted;
        }
        float gain = h->gain;
        float offset = h->offset;
        Ci = Ci * 0.5 * gain + offset + (h->scaled(1) - gain - offset);
    } else {
        Ci *= 0.5;
    }
    Oi = 1;
}
