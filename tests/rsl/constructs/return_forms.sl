/*
 * return_forms: return with a value (also of a conditional expression and of a call), a
 * bare `return;` leaving a void function early, and a function returning a color.
 * Exercises: `return expr;`, `return;`.
 * Expected: limit(0.75) doubles to 1.5, limit(3) stops at 1; bigger(2, 5) = 5;
 * Ci = (1.5, 1, 5), Oi = (0, 0, 1).
 */
void limit(output float x)
{
    if (x > 1) {
        x = 1;
        return;
    }
    x = x * 2;
}

float bigger(float a, b) { return a > b ? a : b; }

color blue() { return color(0, 0, bigger(0, 1)); }

surface return_forms()
{
    float small = 0.75, large = 3;
    limit(small);
    limit(large);
    Ci = color(small, large, bigger(2, 5));
    Oi = blue();
}
