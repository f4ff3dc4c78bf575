/*
 * seed_methods: the seed's method examples (section 6.1.5.5): the standard surface() entry
 * point of a shader object, declared with a `;` after its formals, plus a public method of
 * the general form that returns a value, and a non-public helper.
 * Exercises: public methods with and without a return value, a private helper function
 * in a class, a method calling another function of the class.
 * Expected: Ci = 2 * 0.5 * Cs = Cs, Oi = Os.
 * Fixes against the seed: the seed's surface() is empty; here it sets Ci and Oi.
 */
class seed_methods(float gain = 0.5;)
{
    float doubled(float x) { return 2 * x; }

    public float scaled_gain()
    {
        return doubled(gain);
    }

    public void surface( output color Ci, Oi; )
    {
        Ci = scaled_gain() * Cs;
        Oi = Os;
    }
}
