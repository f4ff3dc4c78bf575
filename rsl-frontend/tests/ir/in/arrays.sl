/* Arrays: a constant initializer, one built element by element, reads and writes with
   floored indices, an element passed to an output parameter (its index evaluated once), and
   an array passed to a function by reference. */
void setone(output float x) { x = 1; }
float total(float v[]) {
    float sum = 0;
    uniform float i;
    for (i = 0; i < arraylength(v); i += 1)
        sum += v[i];
    return sum;
}

surface arrays()
{
    float w[3] = {1, 2, 3};
    float p[2] = {u, v};
    uniform float i = 1;
    w[i] = p[0] * 2;
    setone(w[i + 1]);
    Ci = total(w) + p[1];
    Oi = 1;
}
