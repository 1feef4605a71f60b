/* plot_args: the figure-size options of `glidesim plot`, for run folders
 * (cmd_plot.c) and sweep folders (cmd_plot_sweep.c) alike, so that both
 * refuse the same values before any work: --size WxH (mm, each 20..2000),
 * --dpi (30..2400; NaN is refused too, it once reached a pixel count's
 * float -> int cast), and a PNG of both that cairo cannot hold. */
#ifndef GS_PLOT_ARGS_H
#define GS_PLOT_ARGS_H

#include "plot.h"

/* 0 and the sizes, or -1. */
int gs_plot_parse_size(const char *s, double *width_mm, double *height_mm);
int gs_plot_parse_dpi(const char *s, double *dpi);
/* For a .png output: 0 if cairo can hold the image of file's size and
 * dpi (defaults where 0), else says why and the largest dpi that fits on
 * stderr and returns 2. Other outputs: 0. */
int gs_plot_check_png_size(const char *out, const gs_plot_file_desc *file);

#endif
