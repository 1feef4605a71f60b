/* plot: journal-style figures of glidesim runs (the paper's Figures 7-19)
 * drawn with cairo and pango. gs_plot_draw draws one figure into any cairo
 * context, so the same code makes PNG/SVG/PDF files (gs_plot_write) and the
 * renderer's in-video inset panels. Drawing units are points (1/72 in):
 * fonts and line widths are given in pt. */
#ifndef GS_PLOT_H
#define GS_PLOT_H

#include <cairo.h>

#include "error.h"
#include "run_data.h"

typedef enum gs_plot_figure {
    GS_FIG_TRAJECTORY = 0, /* horizontal plane: xi (north) against eta (east) */
    GS_FIG_VERTICAL,       /* vertical plane: SF, cable and SG at a few instants */
    GS_FIG_HEADING,
    GS_FIG_YAW_RATE,
    GS_FIG_SURGE_SPEED,
    GS_FIG_SWAY_SPEED,
    GS_FIG_RUDDER,
    GS_FIG_TENSION,
    GS_FIG_HEADING_ERROR,
    /* the umbilical (figures_umbilical.c): need run->cable */
    GS_FIG_UMBILICAL_RANGE,     /* min / mean / max segment tension against arc length */
    GS_FIG_UMBILICAL_KYMOGRAPH, /* arc length x time coloured by tension, slack and snaps marked */
    GS_FIG_UMBILICAL_SHAPE,     /* the cable in the vertical plane of its mean direction */
    GS_FIG_TENSION_EXCEEDANCE,  /* P(peak > T) of the top tension with the fitted Weibull */
    GS_FIG_RAINFLOW,            /* rainflow range histogram of the top tension */
    GS_FIG_COUNT
} gs_plot_figure;

const char *gs_plot_figure_name(gs_plot_figure f);
/* 1 for the figures drawn from the cable record (umbilical.nc). */
int gs_plot_figure_needs_cable(gs_plot_figure f);
/* -1 when name is not a figure. */
int gs_plot_figure_from_name(const char *name);

#define GS_PLOT_RUNS_MAX  8
#define GS_PLOT_TEXTS_MAX 96

/* What a draw produced, for tests and for callers that compose panels: the
 * plain text of every label (pango markup stripped) with its box, and where
 * the plot area and legend went. */
typedef struct gs_plot_text {
    char text[160];
    char role[16];     /* title, xlabel, ylabel, xtick, ytick, legend, note */
    double x, y, w, h; /* box in drawing units */
} gs_plot_text;

typedef struct gs_plot_info {
    int n_texts;
    gs_plot_text texts[GS_PLOT_TEXTS_MAX];
    int n_data_paths;                      /* stroked data lines (one per body per run) */
    double area_x, area_y, area_w, area_h; /* plot area */
    double xmin, xmax, ymin, ymax;         /* axis limits in data units */
    int y_down;                            /* 1: ymin at the top (depth axis) */
    int has_legend;
    int legend_outside; /* 1: above the plot area (every spot inside hid data) */
    double legend_x, legend_y, legend_w, legend_h;
    long legend_points_covered; /* data segments/markers under the legend box (0: covers no data) */
} gs_plot_info;

typedef enum gs_plot_body {
    GS_PLOT_BODY_BOTH = 0, /* SF and SG where both apply */
    GS_PLOT_BODY_SG,       /* the glider only (the paper's Figures 13-17) */
    GS_PLOT_BODY_SF
} gs_plot_body;

typedef struct gs_plot_desc {
    gs_plot_figure figure;
    const gs_run_data *const *runs; /* n_runs runs, overlaid */
    int n_runs;
    const char *const *labels; /* n_runs legend labels; NULL or NULL entries -> run->name */
    const char *title;         /* plain text; NULL -> no title */
    gs_plot_body body;         /* ignored by vertical, which always shows both */
    double font_size_pt;       /* 0 -> 9 */
    double line_width_pt;      /* 0 -> 1.1 */
    int window;                /* 1: only samples with t_min_s <= t <= t_max_s (data and axes) */
    double t_min_s, t_max_s;
    int until; /* 1: draw data only up to until_s (axes still fit the whole run) */
    double until_s;
    gs_plot_info *info; /* optional out */
} gs_plot_desc;

/* Draws the figure into cr, in a width x height box at the current origin.
 * Returns 0, or -1 with err (kind GS_ERR_INPUT) if the runs cannot make this
 * figure (e.g. heading-error without a heading target). */
int gs_plot_draw(cairo_t *cr, double width, double height, const gs_plot_desc *desc, gs_error *err);

/* The figure-style video layout's side panels: several figures of one run
 * stacked in a rectangle of a frame, each drawn up to the frame's time with
 * the axes of the whole run (so they do not jump between frames). */
#define GS_PLOT_INSETS_MAX 4
typedef struct gs_plot_insets_desc {
    const gs_run_data *run;
    double t_s;    /* the frame's time */
    int n_figures; /* 0 -> trajectory, heading, tension */
    gs_plot_figure figures[GS_PLOT_INSETS_MAX];
    double font_size;    /* in the context's units; 0 -> from the panel height */
    double gap;          /* between panels; 0 -> a font size */
    gs_plot_info *infos; /* optional out: one per panel, in panel coordinates */
} gs_plot_insets_desc;

/* Draws the panels into [x, x+w] x [y, y+h] of cr (top to bottom). */
int gs_plot_insets_draw(cairo_t *cr, double x, double y, double w, double h, const gs_plot_insets_desc *desc,
                        gs_error *err);

typedef struct gs_plot_file_desc {
    double width_mm, height_mm; /* 0 -> 160 x 100 */
    double dpi;                 /* PNG only; 0 -> 200 */
} gs_plot_file_desc;

/* Writes path (.png, .svg or .pdf, chosen by extension) via a temporary file
 * in the same folder that is renamed into place only when complete. */
int gs_plot_write(const char *path, const gs_plot_file_desc *file, const gs_plot_desc *desc, gs_error *err);

/* The same for any drawing: draw(cr, width, height, user, err) fills the
 * box (points); title goes into the PDF's metadata (NULL: none). */
typedef int (*gs_plot_draw_fn)(cairo_t *cr, double width, double height, const void *user, gs_error *err);
int gs_plot_write_with(const char *path, const gs_plot_file_desc *file, const char *title, gs_plot_draw_fn draw,
                       const void *user, gs_error *err);

/* Releases the process-wide font caches (pango's font map, cairo's static
 * data, fontconfig), so leak checkers see a clean exit. Call at most once,
 * after the last draw, when nothing else in the process uses them. */
void gs_plot_shutdown(void);

/* PNG pixel size for a file desc (rounded to the nearest pixel). */
void gs_plot_png_size(const gs_plot_file_desc *file, int *width_px, int *height_px);

#endif
