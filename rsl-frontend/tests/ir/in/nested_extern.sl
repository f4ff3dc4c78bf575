/* A function nested in the shader body reads and writes a body variable through extern;
   the seed's tiled_texture pattern without the texture: a nested function inside a
   function, and a void function with an early return. */
void note(string what) { printf("%s\n", what); }

color pick(float x) {
    color red() { return color(1, 0, 0); }
    if (x < 0) {
        note("negative");
        return red();
    }
    return color(x, x, x);
}

surface nested_extern(float gain = 2)
{
    float total = 0;
    void add(float amount) {
        extern float total;
        extern uniform float gain;
        total += amount * gain;
    }
    add(u);
    add(1);
    Ci = pick(total);
    Oi = 1;
}
