/* figure_layout: the `render.layout: figure` frame (issue 4): the 3D view
 * on the left, a white column of live plot panels on the right (trajectory
 * so far, heading with its target, umbilical tension), drawn with the plot
 * library for the frame's time. The panels' axes come from the whole run,
 * so the caller simulates the run first and hands in its record; the
 * traces are then cut at each frame's time and the axes never move.
 *
 *   gs_figure_layout_desc fd = {.width = 1280, .height = 720, .run = &rec};
 *   gs_figure_layout *fl = gs_figure_layout_make(&fd, &err);
 *   gs_figure_layout_view_size(fl, &vw, &vh);     // render the 3D view at this size
 *   gs_figure_layout_compose(fl, view, t_s, frame, &err);
 */
#ifndef GS_FIGURE_LAYOUT_H
#define GS_FIGURE_LAYOUT_H

#include <stdint.h>

#include "../sim/error.h"
#include "../sim/record.h"

typedef struct gs_figure_layout_desc {
    int width, height;    /* of the whole frame (even) */
    const gs_record *run; /* the whole run (>= 1 sample); copied */
    const char *name;     /* run name; NULL -> "run" */
} gs_figure_layout_desc;

typedef struct gs_figure_layout gs_figure_layout;

gs_figure_layout *gs_figure_layout_make(const gs_figure_layout_desc *desc, gs_error *err);
void gs_figure_layout_free(gs_figure_layout *fl);
/* Size of the 3D view (even, the frame's height; left edge at x = 0). */
void gs_figure_layout_view_size(const gs_figure_layout *fl, int *width, int *height);
/* The panel column's rectangle in the frame. */
void gs_figure_layout_panel_rect(const gs_figure_layout *fl, int *x, int *y, int *w, int *h);
/* Writes the frame (width*height*4 RGBA, top row first): view (view size,
 * same layout) on the left, the panels drawn up to t_s on the right. */
int gs_figure_layout_compose(gs_figure_layout *fl, const uint8_t *view, double t_s, uint8_t *frame, gs_error *err);

#endif
