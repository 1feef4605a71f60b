/* figures_umbilical: the five figures drawn from a run's cable record
 * (run->cable, read from umbilical.nc): range graph, kymograph, shape,
 * tension exceedance and rainflow histogram. gs_plot_draw hands them here. */
#ifndef GS_FIGURES_UMBILICAL_H
#define GS_FIGURES_UMBILICAL_H

#include <cairo.h>

#include "chart.h"
#include "plot.h"

int gs_plot_draw_umbilical(cairo_t *cr, double width, double height, const gs_plot_desc *desc, gs_error *err);

/* The kymograph's colours: slack (zero tension) in its own colour, tension
 * on a viridis-like scale from 0 to tmax_n (saturating above). */
gs_rgb gs_kymograph_slack_colour(void);
gs_rgb gs_kymograph_colour(double tension_n, double tmax_n);

#endif
