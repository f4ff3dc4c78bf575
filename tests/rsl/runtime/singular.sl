/* The inverse of a singular matrix is the identity. */
surface singular(output varying point moved = 0; output uniform float det = -1;)
{
    uniform matrix z = 0;
    uniform matrix inv = 1 / z;
    det = determinant(inv);
    moved = transform(inv, P);
    Ci = 0;
    Oi = 1;
}
