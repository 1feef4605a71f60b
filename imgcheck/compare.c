/* compare: pixel-by-pixel YIQ comparison, tolerances and the diff picture;
 * see compare.h for the metric and the defaults. */
#include "compare.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Largest YIQ delta between any two RGB colours (a corner pair of the cube). */
#define YIQ_MAX_DELTA 35215.0

/* NTSC YIQ from RGB 0..255, after compositing onto white by alpha. */
static void pixel_yiq(const uint8_t *p, double yiq[3])
{
    double a = p[3] / 255.0;
    double r = 255 + (p[0] - 255) * a, g = 255 + (p[1] - 255) * a, b = 255 + (p[2] - 255) * a;
    yiq[0] = r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
    yiq[1] = r * 0.59597799 - g * 0.27417610 - b * 0.32180189;
    yiq[2] = r * 0.21147017 - g * 0.52261711 + b * 0.31114694;
}

static double pixel_delta(const uint8_t *p, const uint8_t *q)
{
    double s[3], t[3];
    pixel_yiq(p, s);
    pixel_yiq(q, t);
    double dy = s[0] - t[0], di = s[1] - t[1], dq = s[2] - t[2];
    return 0.5053 * dy * dy + 0.299 * di * di + 0.1957 * dq * dq;
}

double gs_pixel_distance(const uint8_t *p, const uint8_t *q)
{
    double d = sqrt(pixel_delta(p, q) / YIQ_MAX_DELTA);
    return d > 1 ? 1 : d;
}

static int resolve_limits(const gs_compare_desc *d, long pixels, gs_compare_result *r, gs_error *err)
{
    if (d->threshold == GS_COMPARE_ANY_CHANGE)
        r->threshold = 0;
    else if (d->threshold == 0)
        r->threshold = GS_COMPARE_DEFAULT_THRESHOLD;
    else if (d->threshold > 0 && d->threshold <= 1)
        r->threshold = d->threshold;
    else
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "threshold", "%g is not in 0..1", d->threshold);
    if (d->max_diff_pixels < 0)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "max_diff_pixels", "%ld is negative", d->max_diff_pixels);
    if (!(d->max_diff_ratio >= 0 && d->max_diff_ratio <= 1))
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "max_diff_ratio", "%g is not in 0..1", d->max_diff_ratio);
    if (d->max_phash_distance < GS_COMPARE_PHASH_EQUAL || d->max_phash_distance > 64)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "max_phash_distance", "%d is not in 0..64",
                            d->max_phash_distance);
    long by_ratio = (long)floor(d->max_diff_ratio * (double)pixels);
    r->allowed_diff_pixels = d->max_diff_pixels > by_ratio ? d->max_diff_pixels : by_ratio;
    r->allowed_phash_distance = d->max_phash_distance == GS_COMPARE_PHASH_EQUAL ? 0
                                : d->max_phash_distance == 0                    ? GS_COMPARE_DEFAULT_PHASH_DISTANCE
                                                                                : d->max_phash_distance;
    return 0;
}

/* Diff-picture colours: why a pixel is marked, readable at a glance. */
static void diff_pixel(uint8_t *out, const uint8_t *b, int level, double over)
{
    if (level == 0) {
        double luma = 0.299 * b[0] + 0.587 * b[1] + 0.114 * b[2];
        uint8_t g = (uint8_t)lround(255 - 0.35 * (255 - luma)); /* faded original */
        out[0] = out[1] = out[2] = g;
    } else if (level == 1) {
        out[0] = 120, out[1] = 190, out[2] = 255; /* changed, but within the threshold */
    } else {
        double f = over <= 0 ? 0 : over >= 0.2 ? 1 : over / 0.2;
        out[0] = 255, out[1] = (uint8_t)lround(210 * (1 - f)), out[2] = 0;
    }
    out[3] = 255;
}

static void result_reset(gs_compare_result *r, const gs_image *a)
{
    memset(r, 0, sizeof *r);
    r->width = a->width;
    r->height = a->height;
    r->pixels = (long)a->width * a->height;
    r->max_x = r->max_y = -1;
    r->bbox_x0 = r->bbox_y0 = r->bbox_x1 = r->bbox_y1 = -1;
}

static void bbox_add(gs_compare_result *r, int x, int y)
{
    if (r->bbox_x0 < 0) {
        r->bbox_x0 = r->bbox_x1 = x;
        r->bbox_y0 = r->bbox_y1 = y;
        return;
    }
    if (x < r->bbox_x0) r->bbox_x0 = x;
    if (x > r->bbox_x1) r->bbox_x1 = x;
    if (y < r->bbox_y0) r->bbox_y0 = y;
    if (y > r->bbox_y1) r->bbox_y1 = y;
}

static void compare_pixels(const gs_image *a, const gs_image *b, gs_compare_result *r, gs_image *diff)
{
    double max_delta = YIQ_MAX_DELTA * r->threshold * r->threshold, worst = -1;
    for (int y = 0; y < a->height; y++)
        for (int x = 0; x < a->width; x++) {
            const uint8_t *p = gs_image_pixel(a, x, y), *q = gs_image_pixel(b, x, y);
            double delta = 0;
            int level = 0; /* 0 same, 1 changed within threshold, 2 beyond */
            if (memcmp(p, q, 4)) {
                level = 1;
                r->changed_pixels++;
                for (int c = 0; c < 4; c++) {
                    int d = p[c] > q[c] ? p[c] - q[c] : q[c] - p[c];
                    if (d > r->max_channel_delta) r->max_channel_delta = d;
                }
                delta = pixel_delta(p, q);
                if (delta > worst) worst = delta, r->max_x = x, r->max_y = y;
                if (delta > max_delta || r->threshold == 0) {
                    level = 2;
                    r->diff_pixels++;
                    bbox_add(r, x, y);
                }
            }
            if (diff) {
                double over = sqrt(delta / YIQ_MAX_DELTA) - r->threshold;
                diff_pixel(gs_image_pixel(diff, x, y), q, level, over);
            }
        }
    r->identical = r->changed_pixels == 0;
    r->max_distance = worst > 0 ? sqrt(worst / YIQ_MAX_DELTA) : 0;
    if (r->max_distance > 1) r->max_distance = 1;
    r->diff_ratio = (double)r->diff_pixels / (double)r->pixels;
}

int gs_image_compare(const gs_image *a, const gs_image *b, const gs_compare_desc *desc, gs_compare_result *out,
                     gs_image *diff, gs_error *err)
{
    gs_compare_desc d = desc ? *desc : (gs_compare_desc){0};
    if (diff) diff->rgba = NULL, diff->width = diff->height = 0;
    if (a->width != b->width || a->height != b->height)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, NULL,
                            "the images differ in size (%dx%d and %dx%d); only same-sized images can be compared",
                            a->width, a->height, b->width, b->height);
    gs_compare_result r;
    result_reset(&r, a);
    if (resolve_limits(&d, r.pixels, &r, err)) return -1;
    if (diff && gs_image_make(diff, a->width, a->height, err)) return -1;
    compare_pixels(a, b, &r, diff);
    r.phash_a = gs_image_phash(a);
    r.phash_b = gs_image_phash(b);
    r.phash_distance = gs_phash_distance(r.phash_a, r.phash_b);
    r.pass = r.diff_pixels <= r.allowed_diff_pixels && r.phash_distance <= r.allowed_phash_distance;
    *out = r;
    return 0;
}

void gs_compare_explain(const gs_compare_result *r, char *buf, int size)
{
    int n = 0;
    buf[0] = '\0';
    if (r->diff_pixels > r->allowed_diff_pixels)
        n += snprintf(buf, (size_t)size, "%ld pixels differ beyond threshold %g (%ld allowed), in x %d..%d, y %d..%d",
                      r->diff_pixels, r->threshold, r->allowed_diff_pixels, r->bbox_x0, r->bbox_x1, r->bbox_y0,
                      r->bbox_y1);
    if (r->phash_distance > r->allowed_phash_distance && n < size)
        snprintf(buf + n, (size_t)(size - n), "%sperceptual-hash distance %d > %d allowed", n ? "; " : "",
                 r->phash_distance, r->allowed_phash_distance);
}
