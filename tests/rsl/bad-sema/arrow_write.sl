// expect: error 7:9 cannot assign through `->`: members of another shader are read-only (call a setter method)
// arrow_write: an assignment to a co-shader member through the arrow operator; the caret is at the target.
surface arrow_write()
{
    shader h = getshader("helper");
    if (h != null)
        h->gain = 1;
    Ci = Cs;
    Oi = Os;
}
