// broken.h: a header with a syntax error (a missing `;`) for tests/rsl/bad/include_broken.sl.
// The diagnostic must name this file, line 5, column 17 (just after the `2`).
float helper(float x)
{
    return x * 2
}
