/* Derivatives taken inside both branches of a varying if. */
surface deriv_in_if(output varying float d = -1;)
{
    float f = s * s;
    if (t > 0.4) {
        d = Du(f) + Du(u * 2);
    } else {
        d = Dv(t * 3);
    }
}
