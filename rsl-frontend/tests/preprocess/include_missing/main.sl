before
#include "nowhere.h"
#include <also/none.h>
after
