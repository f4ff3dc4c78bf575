// cycle_a.h: one half of an include cycle for tests/rsl/bad/include_cycle.sl: includes cycle_b.h.
#include "cycle_b.h"
