/* test_imgcheck_synth: procedural test pictures for the imgcheck tests, a
 * small stand-in for a rendered frame: sky gradient, sea with wave stripes, a
 * surface float on the horizon, a 1-px umbilical down to a submerged glider.
 * Each feature can be changed on purpose (moved, hidden, recoloured), which
 * is what the mutation tests need; no binary blobs in the tree. */
#ifndef GS_TEST_IMGCHECK_SYNTH_H
#define GS_TEST_IMGCHECK_SYNTH_H

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "image.h"

/* <build>/imgcheck-tmp/<prefix>-<name>; four results may be held at once. */
static inline const char *synth_tmp_path(const char *prefix, const char *name)
{
    static char buf[4][1024];
    static int k;
    mkdir(GS_TEST_BINARY_DIR "/imgcheck-tmp", 0777);
    char *p = buf[k++ % 4];
    snprintf(p, 1024, GS_TEST_BINARY_DIR "/imgcheck-tmp/%s-%s", prefix, name);
    return p;
}

typedef struct synth_desc {
    int width, height; /* 0 -> 320 x 180 */
    int float_dx;      /* float (and cable top) moved right by this many pixels */
    bool hide_cable;
    int water_dr, water_dg, water_db; /* added to every sea pixel */
    int brighten;                     /* added to every channel of every pixel */
} synth_desc;

static inline int synth_clamp(int v) { return v < 0 ? 0 : v > 255 ? 255 : v; }

static inline void synth_put(gs_image *img, int x, int y, int r, int g, int b)
{
    if (x < 0 || y < 0 || x >= img->width || y >= img->height) return;
    uint8_t *p = gs_image_pixel(img, x, y);
    p[0] = (uint8_t)synth_clamp(r), p[1] = (uint8_t)synth_clamp(g), p[2] = (uint8_t)synth_clamp(b);
    p[3] = 255;
}

static inline void synth_rect(gs_image *img, int x0, int y0, int x1, int y1, int r, int g, int b)
{
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) synth_put(img, x, y, r, g, b);
}

/* 1-px line by Bresenham's rule. */
static inline void synth_line(gs_image *img, int x0, int y0, int x1, int y1, int r, int g, int b)
{
    int dx = abs(x1 - x0), dy = -abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int e = dx + dy;
    for (;;) {
        synth_put(img, x0, y0, r, g, b);
        if (x0 == x1 && y0 == y1) break;
        int e2 = 2 * e;
        if (e2 >= dy) e += dy, x0 += sx;
        if (e2 <= dx) e += dx, y0 += sy;
    }
}

/* Horizon row (first sea row) of a synth picture of height h. */
static inline int synth_horizon(int h) { return h * 7 / 18; }

static inline bool synth_make(gs_image *img, const synth_desc *d)
{
    int w = d->width ? d->width : 320, h = d->height ? d->height : 180;
    if (gs_image_make(img, w, h, NULL)) return false;
    int hz = synth_horizon(h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (y < hz) {
                synth_put(img, x, y, 150 + 50 * y / hz, 190 + 30 * y / hz, 230 + 10 * y / hz);
            } else {
                int depth = (y - hz) * 40 / (h - hz);
                int t = (x + 3 * y) % 40, wave = (t < 20 ? t : 40 - t) * 12 / 20; /* triangle */
                synth_put(img, x, y, 20 + wave - depth / 2 + d->water_dr, 70 + wave - depth + d->water_dg,
                          110 + wave - depth + d->water_db);
            }
        }
    int fx = w * 148 / 320 + d->float_dx, fy = hz - 6;
    synth_rect(img, 130 * w / 320, h * 150 / 180, 170 * w / 320, h * 155 / 180, 60, 60, 70); /* glider */
    if (!d->hide_cable) synth_line(img, fx + 10, hz + 2, 150 * w / 320, h * 150 / 180 - 1, 200, 190, 80);
    synth_rect(img, fx, fy, fx + 23, hz + 1, 240, 140, 30); /* float */
    if (d->brighten) {
        long n = (long)w * h * 4;
        for (long i = 0; i < n; i++)
            if (i % 4 != 3) img->rgba[i] = (uint8_t)synth_clamp(img->rgba[i] + d->brighten);
    }
    return true;
}

/* An unrelated picture of the same size: a diagonal gradient under a
 * coarse checkerboard. */
static inline bool synth_unrelated(gs_image *img, int w, int h)
{
    if (gs_image_make(img, w, h, NULL)) return false;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int check = ((x / 45) + (y / 45)) % 2 ? 90 : 0;
            synth_put(img, x, y, 40 + check + x / 4, 200 - check - y / 2, 60 + check);
        }
    return true;
}

/* Pixels whose RGBA bytes differ, counted directly. */
static inline long synth_count_changed(const gs_image *a, const gs_image *b)
{
    long n = 0, total = (long)a->width * a->height;
    for (long i = 0; i < total; i++)
        for (int c = 0; c < 4; c++)
            if (a->rgba[i * 4 + c] != b->rgba[i * 4 + c]) {
                n++;
                break;
            }
    return n;
}

#endif
