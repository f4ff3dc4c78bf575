#define HDR "h.h"
#define ANGLED <h.h>
#include HDR
#include ANGLED
#include "once.h"
#include "once.h"
end
