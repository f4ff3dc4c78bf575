// expect: error 3:10 cannot open include file "no_such_header.h"
// include_missing: an #include of a file that does not exist; the caret is at the file name.
#include "no_such_header.h"

surface include_missing()
{
    Ci = Cs;
    Oi = Os;
}
