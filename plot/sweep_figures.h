/* sweep_figures: figures of a sweep folder (glidesim sweep's results.csv,
 * climate.json and case summaries): speed-map (mean SG speed over the Hs x
 * period bins of a scatter diagram, occurrence weights written in; slack-map and
 * tension-map the same for the slack fraction and the maximum tension), speed-polar
 * (mean speed against the wave direction relative to the heading, one curve
 * per Hs, like a sailing polar) and sweep-scatter (any result column against
 * any varied key: every case a point, the mean per value a line). */
#ifndef GS_SWEEP_FIGURES_H
#define GS_SWEEP_FIGURES_H

#include <cairo.h>

#include "error.h"
#include "plot.h"

typedef enum gs_sweep_figure {
    GS_SWEEP_FIG_SPEED_MAP = 0,
    GS_SWEEP_FIG_SPEED_POLAR,
    GS_SWEEP_FIG_SCATTER,
    GS_SWEEP_FIG_SLACK_MAP,   /* slack fraction per bin, as speed-map */
    GS_SWEEP_FIG_TENSION_MAP, /* maximum tension per bin, as speed-map */
    GS_SWEEP_FIG_MONTHS       /* climate-months: the expected speed per month */
} gs_sweep_figure;

/* -1 when name is not a sweep figure. */
int gs_sweep_figure_from_name(const char *name);

typedef struct gs_sweep_plot_desc {
    gs_sweep_figure figure;
    const char *dir;     /* the sweep folder */
    const char *x_key;   /* sweep-scatter: a column of results.csv (a varied key, seed); NULL: the first varied key */
    const char *y_col;   /* sweep-scatter: NULL -> sg_speed_mean_m_s */
    const char *title;   /* NULL: none */
    double font_size_pt; /* 0 -> 9 */
    gs_plot_info *info;  /* optional out (speed-map, sweep-scatter: the chart's) */
} gs_sweep_plot_desc;

/* Draws into cr (width x height points). -1 with err: the folder lacks
 * what the figure needs (GS_ERR_INPUT, naming the file and column). */
int gs_sweep_plot_draw(cairo_t *cr, double width, double height, const gs_sweep_plot_desc *d, gs_error *err);
/* To a .png, .svg or .pdf file, as gs_plot_write. */
int gs_sweep_plot_write(const char *path, const gs_plot_file_desc *file, const gs_sweep_plot_desc *d, gs_error *err);

#endif
