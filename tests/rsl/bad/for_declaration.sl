// expect: error 6:10 a variable cannot be declared in the initialization of a for loop
// for_declaration: a C-style declaration in a for header, which RSL does not allow (declare the counter before the loop).
surface for_declaration()
{
    float total = 0;
    for (float i = 0; i < 3; i += 1)
        total += i;
    Ci = total;
    Oi = Os;
}
