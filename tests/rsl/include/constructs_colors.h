/*
 * constructs_colors.h: included by constructs_common.h from the same folder, to check that
 * a nested #include "..." is looked up next to the header that names it.
 */
#ifndef CONSTRUCTS_COLORS_H
#define CONSTRUCTS_COLORS_H

#define LUMA_R 0.299
#define LUMA_G 0.587
#define LUMA_B 0.114

#endif
