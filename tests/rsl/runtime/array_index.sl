/* Array indices out of range, read and write, negative too, uniform and varying. */
surface array_index(output varying float rd = 0; output varying float neg = 0;
                    output varying float vr = 0; output varying float wr = 0;)
{
    float a[3] = { 10, 20, 30 };
    rd = a[3];
    neg = a[-1];
    vr = a[s * 4];
    float b[2] = { 1, 2 };
    b[-1] = 7;
    b[s * 3] = 5;
    wr = b[0] + b[1];
    Ci = 0;
    Oi = 1;
}
