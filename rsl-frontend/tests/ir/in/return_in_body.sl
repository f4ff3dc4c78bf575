/* A void function that returns early: its body is a region and the return an exit. */
void clamp_ci(float limit) {
    if (limit <= 0)
        return;
    Ci = min(Ci, color(limit));
}

surface return_in_body(float cutoff = 0.5)
{
    Ci = Cs;
    Oi = Os;
    clamp_ci(cutoff);
    clamp_ci(u);
}
