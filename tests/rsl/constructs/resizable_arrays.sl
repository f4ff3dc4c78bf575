/*
 * resizable_arrays: arrays declared without a size and grown at run time: resize() and
 * push() on a local, a color array filled by push(), a uniform resizable array, and a
 * function that resizes its output array formal.
 * Exercises: `float a[];`, resize(), push(), arraylength() of a resized array, an output
 * array formal.
 * Expected: values = {1, 2, 3, 4} (length 4), cols = {Cs, Cs * 0.5} (length 2),
 * counts = {} then {5} (length 1), collected = {3, 6} (length 2);
 * Ci = (4 + 4, 2 + 1, 2 + 6 + 5) = (8, 3, 13), Oi = cols[1] = (0.5, 0.5, 0.5).
 */
void collect(output float vals[]; float k)
{
    resize(vals, 0);
    push(vals, k);
    push(vals, k * 2);
}

surface resizable_arrays()
{
    float values[];
    resize(values, 3);
    values[0] = 1;
    values[1] = 2;
    values[2] = 3;
    push(values, 4);

    color cols[];
    push(cols, Cs);
    push(cols, Cs * 0.5);

    uniform float counts[];
    push(counts, 5);

    float collected[];
    collect(collected, 3);

    Ci = color(arraylength(values) + values[3],
               arraylength(cols) + arraylength(counts),
               arraylength(collected) + collected[1] + counts[0]);
    Oi = cols[1];
}
