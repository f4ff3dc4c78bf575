#error stop here
#warning be careful /* trailing comment */
#pragma annotation "x" "y"
#
# /* just a comment */
#foo bar
#include_next <x.h>
#line 100
__LINE__
#line 200 "other.sl"
__LINE__ __FILE__
#define L __LINE__
L
# 7 "gnu.sl" 1
__LINE__ __FILE__
