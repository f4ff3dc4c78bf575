// cycle_b.h: the other half of the cycle: includes cycle_a.h, which is still being included.
// The diagnostic belongs on the #include below: line 3, column 10 (the file name).
#include "cycle_a.h"
