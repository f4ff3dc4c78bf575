/*
 * arrow_helper: a co-shader for arrow_members_methods.sl: a class with a public parameter
 * (gain), a public member (offset), a void method with an output parameter and a method
 * returning a value.
 * Exercises: a class meant to be reached through a shader handle.
 */
class arrow_helper(float gain = 2;)
{
    public uniform float offset = 0.25;

    public void tint(color c; output color result)
    {
        result = c * color(1, 0.5, 0.25);
    }

    public float scaled(float x)
    {
        return x * gain + offset;
    }
}
