// expect: error 3:10 include cycle: include/cycle_b.h includes cycle_a.h, which is still being included (the position is in include/cycle_b.h, line 3, column 10)
// include_cycle: two headers without guards that include each other.
#include "include/cycle_a.h"

surface include_cycle()
{
    Ci = Cs;
    Oi = Os;
}
