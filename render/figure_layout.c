/* figure_layout: see figure_layout.h. The panels are drawn into a cairo
 * image of the column each frame and composed over the frame with the
 * integer source-over of compose.c, so frames stay exact and repeatable
 * (cairo's software rasterizer and pango are deterministic for the same
 * input). */
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "../plot/plot.h"
#include "compose.h"
#include "figure_layout.h"

struct gs_figure_layout {
    int width, height; /* frame */
    int view_w;        /* 3D view: view_w x height at x = 0 */
    int col_x, col_w;  /* panel column: col_w x height at x = col_x */
    double pad;        /* white margin around the panels, px */
    double scale;      /* panels drawn at this many units per px (>= 1) */
    gs_run_data run;
    cairo_surface_t *surface; /* col_w x height, ARGB32 */
};

gs_figure_layout *gs_figure_layout_make(const gs_figure_layout_desc *d, gs_error *err)
{
    if (d->width < 16 || d->height < 16 || d->width % 2 || d->height % 2) {
        gs_error_set(err, GS_ERR_INPUT, "", 0, "render.width", "frame size %d x %d: even, >= 16 needed", d->width,
                     d->height);
        return NULL;
    }
    gs_figure_layout *fl = calloc(1, sizeof *fl);
    if (!fl) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        return NULL;
    }
    fl->width = d->width;
    fl->height = d->height;
    /* two thirds for the view: at 16:9 it is then about 4:3, the shape the
     * cameras' fields of view were chosen for; the column keeps panels of
     * roughly 16:9 when three are stacked */
    fl->view_w = 2 * (int)(d->width / 3.0 + 0.5);
    fl->col_x = fl->view_w;
    fl->col_w = d->width - fl->view_w;
    fl->pad = d->height / 60.0 > 3.0 ? d->height / 60.0 : 3.0;
    /* below 360 px the three panels would not fit their tick labels: they
     * are drawn as on a 360 px column and shrunk (small previews only) */
    fl->scale = d->height < 360 ? 360.0 / d->height : 1.0;
    if (gs_run_data_from_record(&fl->run, d->run, d->name ? d->name : "run", err)) {
        free(fl);
        return NULL;
    }
    fl->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, fl->col_w, fl->height);
    if (cairo_surface_status(fl->surface) != CAIRO_STATUS_SUCCESS) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "cannot make a %d x %d cairo image", fl->col_w, fl->height);
        gs_figure_layout_free(fl);
        return NULL;
    }
    return fl;
}

void gs_figure_layout_free(gs_figure_layout *fl)
{
    if (!fl) return;
    if (fl->surface) cairo_surface_destroy(fl->surface);
    gs_run_data_free(&fl->run);
    free(fl);
}

void gs_figure_layout_view_size(const gs_figure_layout *fl, int *w, int *h)
{
    *w = fl->view_w;
    *h = fl->height;
}

void gs_figure_layout_panel_rect(const gs_figure_layout *fl, int *x, int *y, int *w, int *h)
{
    *x = fl->col_x;
    *y = 0;
    *w = fl->col_w;
    *h = fl->height;
}

static void copy_view(const gs_figure_layout *fl, const uint8_t *view, uint8_t *frame)
{
    size_t vrow = (size_t)fl->view_w * 4, frow = (size_t)fl->width * 4;
    for (int y = 0; y < fl->height; y++) memcpy(frame + (size_t)y * frow, view + (size_t)y * vrow, vrow);
}

int gs_figure_layout_compose(gs_figure_layout *fl, const uint8_t *view, double t_s, uint8_t *frame, gs_error *err)
{
    copy_view(fl, view, frame);
    cairo_t *cr = cairo_create(fl->surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    gs_plot_insets_desc id = {.run = &fl->run, .t_s = t_s};
    double k = fl->scale;
    cairo_scale(cr, 1.0 / k, 1.0 / k);
    int rc = gs_plot_insets_draw(cr, k * fl->pad, k * fl->pad, k * (fl->col_w - 2 * fl->pad),
                                 k * (fl->height - 2 * fl->pad), &id, err);
    if (rc == 0 && cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        rc = gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "cairo: %s", cairo_status_to_string(cairo_status(cr)));
    cairo_destroy(cr);
    cairo_surface_flush(fl->surface);
    if (rc) return -1;
    gs_compose_argb32(frame, fl->width, fl->height, cairo_image_surface_get_data(fl->surface),
                      cairo_image_surface_get_stride(fl->surface), fl->col_w, fl->height, fl->col_x, 0);
    return 0;
}
