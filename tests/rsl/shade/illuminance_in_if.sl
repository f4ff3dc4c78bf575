/* An illuminance loop that runs only where s > 0.5; elsewhere the colour is blue. */
surface illuminance_in_if()
{
    color c = 0;
    if (s > 0.5) {
        illuminance(P, N, PI / 2) {
            c += Cl * (normalize(L) . normalize(N));
        }
    } else {
        c = color(0, 0, 1);
    }
    Ci = c;
    Oi = 1;
}
