/* plot_args: see plot_args.h. */
#include "plot_args.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int gs_plot_parse_size(const char *s, double *w, double *h)
{
    char *end;
    *w = strtod(s, &end);
    if (end == s || (*end != 'x' && *end != 'X')) return -1;
    const char *p = end + 1;
    *h = strtod(p, &end);
    if (end == p || *end != '\0') return -1;
    return (*w >= 20 && *w <= 2000 && *h >= 20 && *h <= 2000) ? 0 : -1;
}

int gs_plot_parse_dpi(const char *s, double *dpi)
{
    char *end;
    *dpi = strtod(s, &end);
    return end != s && !*end && *dpi >= 30 && *dpi <= 2400 ? 0 : -1;
}

int gs_plot_check_png_size(const char *out, const gs_plot_file_desc *file)
{
    /* --size and --dpi are each in range, but a PNG of both may not be:
     * cairo's image surfaces stop at 32767 pixels a side, and the pixels
     * are held in memory (4 bytes each). */
    size_t ol = strlen(out);
    if (ol < 4 || strcmp(out + ol - 4, ".png")) return 0;
    double w_mm = file->width_mm > 0 ? file->width_mm : 160, h_mm = file->height_mm > 0 ? file->height_mm : 100;
    double dpi = file->dpi > 0 ? file->dpi : 200;
    double wpx = w_mm / 25.4 * dpi, hpx = h_mm / 25.4 * dpi, side = wpx > hpx ? wpx : hpx;
    const double max_side = 32767, max_pixels = 268435456.0; /* 1 GiB of ARGB */
    if (side > max_side || wpx * hpx > max_pixels) {
        double dpi_side = max_side / (side / dpi), dpi_area = dpi * sqrt(max_pixels / (wpx * hpx));
        fprintf(stderr,
                "glidesim plot: --size %gx%g mm at --dpi %g is a %.0fx%.0f pixel PNG; at most 32767 pixels a "
                "side and 268 million pixels: use --dpi %.0f or less for this size (or SVG/PDF)\n",
                w_mm, h_mm, dpi, wpx, hpx, floor(dpi_side < dpi_area ? dpi_side : dpi_area));
        return 2;
    }
    return 0;
}
