#include "local.h"
#include <sys.h>
#include <only2.h>
#include "sub/deep.h"
main_end
