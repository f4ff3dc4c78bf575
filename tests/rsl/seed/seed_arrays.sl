/*
 * seed_arrays: the seed's array examples (section 6.1.2.7).
 * Exercises: a sized array with a list initializer, a sized array initialized with a
 * scalar, an array whose size comes from its initializer, arraylength(), indexing.
 * Expected: array_length = 3, elem_2 = 1, t4[3] = 3, so Ci = (3, 1, 3), Oi = (1, 1, 1).
 * Fixes against the seed: its arrays are named `t`, which is the predefined texture
 * coordinate and may not be redeclared, and it declares `t` three times; here they are
 * t4, t3 and tl. The seed's comment on `color n[10] = 1` says only the first element is set
 * while its text says every element is; this file does not depend on either reading.
 */
surface seed_arrays()
{
    float t4[4] = { 0, 1, 2, 3 };
    color n[10] = 1;
    float t3[] = { 1, 2, 3 };          /* the size, 3, comes from the list */
    float array_length = arraylength(t3);
    float tl[4] = 1;
    float elem_2 = tl[2];

    Ci = color(array_length, elem_2, t4[3]);
    Oi = n[0];
}
