/*
 * seed_strings: the seed's string declarations (section 6.1.2.5): a single literal and a
 * run of adjacent literals that the compiler joins into one.
 * Exercises: string locals, adjacent literal joining, == on strings.
 * Expected: name2 is "s1s2sN", so Ci = (1, 1, 1).
 * Fixes against the seed: the seed's `... "sN"` is written out as three literals; the
 * second variable is name2 (the seed reuses `name`).
 */
surface seed_strings()
{
    string name = "value";
    string name2 = "s1" "s2" "sN";

    if (name2 == "s1s2sN" && name != "")
        Ci = 1;
    else
        Ci = 0;
    Oi = 1;
}
