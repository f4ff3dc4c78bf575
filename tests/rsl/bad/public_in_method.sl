// expect: error 7:9 a method cannot be defined inside another method (`public` cannot start a statement)
// public_in_method: a public method nested in the body of a method of a class.
class public_in_method()
{
    public void surface(output color Ci, Oi)
    {
        public float inner() { return 1; }
        Ci = Cs;
        Oi = Os;
    }
}
