/* title_card: see title_card.h. */
#include <cairo.h>
#include <pango/pangocairo.h>
#include <stdlib.h>

#include "compose.h"
#include "title_card.h"

struct gs_title_card {
    int width, height, x, y;
    cairo_surface_t *band;
};

static PangoLayout *text_layout(cairo_t *cr, const char *text, double px, int bold, int width_px)
{
    PangoLayout *l = pango_cairo_create_layout(cr);
    PangoFontDescription *f = pango_font_description_from_string(bold ? "DejaVu Sans Bold" : "DejaVu Sans");
    pango_font_description_set_absolute_size(f, px * PANGO_SCALE);
    pango_layout_set_font_description(l, f);
    pango_font_description_free(f);
    pango_layout_set_width(l, width_px * PANGO_SCALE);
    pango_layout_set_alignment(l, PANGO_ALIGN_CENTER);
    pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
    pango_layout_set_text(l, text, -1);
    return l;
}

gs_title_card *gs_title_card_make(int width, int height, const char *title, const char *subtitle)
{
    gs_title_card *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->width = width, c->height = height;
    /* a dark band across the middle third of the frame */
    double px = height / 14.0;
    int bw = width, bh = (int)(height * 0.34);
    c->x = 0, c->y = (height - bh) / 2;
    c->band = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, bw, bh);
    if (cairo_surface_status(c->band) != CAIRO_STATUS_SUCCESS) {
        gs_title_card_free(c);
        return NULL;
    }
    cairo_t *cr = cairo_create(c->band);
    cairo_set_source_rgba(cr, 0.02, 0.05, 0.08, 0.72);
    cairo_paint(cr);
    int text_w = (int)(bw * 0.9);
    PangoLayout *lt = text_layout(cr, title ? title : "", px, 1, text_w);
    PangoLayout *ls = text_layout(cr, subtitle ? subtitle : "", px * 0.5, 0, text_w);
    int th, sh;
    pango_layout_get_pixel_size(lt, NULL, &th);
    pango_layout_get_pixel_size(ls, NULL, &sh);
    double gap = subtitle && subtitle[0] ? px * 0.35 : 0.0, y0 = (bh - th - gap - (gap > 0 ? sh : 0)) / 2.0;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, (bw - text_w) / 2.0, y0);
    pango_cairo_show_layout(cr, lt);
    if (gap > 0) {
        cairo_set_source_rgb(cr, 0.85, 0.90, 0.95);
        cairo_move_to(cr, (bw - text_w) / 2.0, y0 + th + gap);
        pango_cairo_show_layout(cr, ls);
    }
    g_object_unref(lt);
    g_object_unref(ls);
    cairo_destroy(cr);
    cairo_surface_flush(c->band);
    return c;
}

void gs_title_card_free(gs_title_card *c)
{
    if (!c) return;
    if (c->band) cairo_surface_destroy(c->band);
    free(c);
}

void gs_title_card_draw(const gs_title_card *c, uint8_t *rgba)
{
    gs_compose_argb32(rgba, c->width, c->height, cairo_image_surface_get_data(c->band),
                      cairo_image_surface_get_stride(c->band), cairo_image_surface_get_width(c->band),
                      cairo_image_surface_get_height(c->band), c->x, c->y);
}
