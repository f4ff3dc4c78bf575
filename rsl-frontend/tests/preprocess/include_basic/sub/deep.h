#include "sibling.h"
deep_h
