__FILE__ __LINE__
__RSLC__
#include "h.h"
#if defined(BMRT) || defined(PRMAN) || defined(AQSIS) || defined(DELIGHT)
renderer
#endif
#ifdef __DATE__
date
#endif
#ifdef __TIME__
time
#endif
FROM_CMD VALUED EMPTYDEF
#ifdef REMOVED
removed
#endif
F(5)
#define AT_LINE __LINE__
AT_LINE
