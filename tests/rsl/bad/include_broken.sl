// expect: error 5:17 missing `;` after the return statement (the position is in include/broken.h, line 5, column 17)
// include_broken: an included header with a syntax error; the diagnostic names the header and its line.
#include "include/broken.h"

surface include_broken()
{
    Ci = helper(0.5);
    Oi = Os;
}
