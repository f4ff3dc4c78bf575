/* A shader class: parameters, members with initializers (a constant one set once per
   instance, the others at the start of begin), public methods that stay methods, a private
   helper inlined where it is called. */
class class_object(float Kd = 0.8; color tint = 1)
{
    constant float scale = 2;
    varying color base = 0;
    float bias = 0.1;

    float shade(float x) { return x * scale + bias; }

    public void begin() {
        bias = 0.2;
    }

    public void surface(output color Ci, Oi) {
        base = tint * Kd;
        Ci = base * shade(u);
        Oi = 1;
    }
}
