/* test_render_figure: the `render.layout: figure` frame, rendered in-process
 * at 640x360 from a 6 s simulation. The frame has the frame size (nothing
 * written past it), its left part is exactly the 3D view the renderer makes
 * at the view size, its right column holds traces in the plot palette's
 * colours where the plain frame has none of them, the traces grow with the
 * frame's time, two renders (and OSMesa and EGL) give the same bytes, and a
 * run with a heading target works as one without. A 320x180 preview (the
 * panels drawn larger and shrunk) still makes a complete frame. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../render/figure_layout.h"
#include "../render/render_run.h"
#include "../sim/sim.h"

enum { W = 640, H = 360, GUARD = 64 };
#define T_FRAME_S 4.0
#define PI        3.14159265358979323846

/* Condition B sea, a 20 deg rudder from t = 1 s (a turn, so the trajectory
 * bends), top camera (only sea in view: no sky colours to confuse with the
 * plot's blue). */
static gs_sim_desc scene_desc(int heading_control)
{
    gs_sim_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 6.0;
    d.seed = 5;
    d.sea.hs_m = 1.25;
    d.sea.peak_frequency_rad_s = 0.84;
    if (heading_control) {
        d.control.mode = GS_CONTROL_HEADING_PID;
        d.control.heading_target_rad = 20.0 * PI / 180.0;
        d.control.kp = 1.0;
    } else {
        d.control.schedule_len = 1;
        d.control.schedule[0].t_s = 1.0;
        d.control.schedule[0].rudder_rad = 20.0 * PI / 180.0;
    }
    return d;
}

static gs_render_settings settings(const char *layout, const char *backend, int w, int h)
{
    gs_render_settings rs;
    memset(&rs, 0, sizeof rs);
    rs.width = w;
    rs.height = h;
    snprintf(rs.camera, sizeof rs.camera, "top");
    snprintf(rs.layout, sizeof rs.layout, "%s", layout);
    snprintf(rs.backend, sizeof rs.backend, "%s", backend);
    return rs;
}

/* The frame followed by GUARD sentinel bytes. */
static uint8_t *frame(const gs_sim_desc *d, const gs_render_settings *rs, double t_s)
{
    size_t n = (size_t)rs->width * (size_t)rs->height * 4;
    uint8_t *px = malloc(n + GUARD);
    memset(px, 0xA5, n + GUARD);
    gs_error err;
    memset(&err, 0, sizeof err);
    int rc = gs_render_scene_frame(d, rs, t_s, px, &err);
    if (rc) fprintf(stderr, "render: %s\n", err.message);
    assert_int_equal(rc, 0);
    for (size_t i = n; i < n + GUARD; i++) assert_int_equal(px[i], 0xA5);
    return px;
}

/* Pixels of a line drawn in a palette colour c over white, antialiased:
 * white + a (c - white) with coverage a >= 0.5 (so a thin line still counts
 * and a colour merely near the palette does not). */
static int on_white_blend(const uint8_t *p, const int c[3])
{
    int k = c[0] < c[2] ? 0 : 2; /* the channel farthest from white */
    double a = (255.0 - p[k]) / (255.0 - c[k]);
    if (a < 0.5 || a > 1.05) return 0;
    for (int ch = 0; ch < 3; ch++)
        if (fabs(p[ch] - (255.0 + a * (c[ch] - 255.0))) > 8.0) return 0;
    return 1;
}

static const int BLUE[3] = {0, 114, 178};      /* palette 0: SG (#0072B2) */
static const int VERMILLION[3] = {213, 94, 0}; /* palette 1: SF (#D55E00) */

static long count_in_panels(const uint8_t *px, int x0, const int c[3])
{
    long n = 0;
    for (int y = 0; y < H; y++)
        for (int x = x0; x < W; x++) n += on_white_blend(px + ((size_t)y * W + x) * 4, c);
    return n;
}

static int panel_x_for(int w, int h)
{
    gs_record rec;
    gs_record_init(&rec);
    gs_sample s;
    memset(&s, 0, sizeof s);
    gs_record_push(&rec, &s);
    gs_figure_layout_desc fd = {.width = w, .height = h, .run = &rec};
    gs_error err;
    gs_figure_layout *fl = gs_figure_layout_make(&fd, &err);
    assert_non_null(fl);
    int vw, vh, px, py, pw, ph;
    gs_figure_layout_view_size(fl, &vw, &vh);
    gs_figure_layout_panel_rect(fl, &px, &py, &pw, &ph);
    /* the view and the column tile the frame */
    assert_int_equal(vh, h);
    assert_int_equal(vw % 2, 0);
    assert_int_equal(px, vw);
    assert_int_equal(px + pw, w);
    assert_int_equal(py, 0);
    assert_int_equal(ph, h);
    /* about two thirds for the view */
    assert_true(vw > w / 2 && vw < 3 * w / 4);
    gs_figure_layout_free(fl);
    gs_record_free(&rec);
    return px;
}

static int panel_x(void) { return panel_x_for(W, H); }

static void test_view_left_panels_right(void **state)
{
    (void)state;
    int x0 = panel_x();
    gs_sim_desc d = scene_desc(0);
    gs_render_settings fig = settings("figure", "", W, H), plain = settings("plain", "", W, H);
    uint8_t *f = frame(&d, &fig, T_FRAME_S), *p = frame(&d, &plain, T_FRAME_S);
    for (size_t i = 3; i < (size_t)W * H * 4; i += 4) assert_int_equal(f[i], 255);

    /* the left part is the renderer's frame at the view size, byte for byte */
    gs_render_settings view = settings("plain", "", x0, H);
    uint8_t *v = frame(&d, &view, T_FRAME_S);
    for (int y = 0; y < H; y++) assert_memory_equal(f + (size_t)y * W * 4, v + (size_t)y * x0 * 4, (size_t)x0 * 4);

    long sg = count_in_panels(f, x0, BLUE), sf = count_in_panels(f, x0, VERMILLION);
    long sg_plain = count_in_panels(p, x0, BLUE), sf_plain = count_in_panels(p, x0, VERMILLION);
    fprintf(stderr, "palette pixels in the column: figure SG %ld SF %ld, plain SG %ld SF %ld\n", sg, sf, sg_plain,
            sf_plain);
    assert_true(sg >= 40);
    assert_true(sf >= 40);
    assert_int_equal(sg_plain, 0);
    assert_int_equal(sf_plain, 0);
    /* the column's background is the figure's white; the plain frame's sea is not */
    long white = 0, white_plain = 0;
    for (int y = 0; y < H; y++)
        for (int x = x0; x < W; x++) {
            const uint8_t *a = f + ((size_t)y * W + x) * 4, *b = p + ((size_t)y * W + x) * 4;
            white += a[0] == 255 && a[1] == 255 && a[2] == 255;
            white_plain += b[0] == 255 && b[1] == 255 && b[2] == 255;
        }
    assert_true(white > (long)(W - x0) * H / 3);
    assert_int_equal(white_plain, 0);
    free(f);
    free(p);
    free(v);
}

/* Live panels: at a later time more of each trace is drawn. */
static void test_traces_grow_with_time(void **state)
{
    (void)state;
    int x0 = panel_x();
    gs_sim_desc d = scene_desc(0);
    gs_render_settings fig = settings("figure", "", W, H);
    uint8_t *early = frame(&d, &fig, 1.0), *late = frame(&d, &fig, 5.5);
    long e = count_in_panels(early, x0, BLUE) + count_in_panels(early, x0, VERMILLION);
    long l = count_in_panels(late, x0, BLUE) + count_in_panels(late, x0, VERMILLION);
    fprintf(stderr, "palette pixels: t = 1 s %ld, t = 5.5 s %ld\n", e, l);
    assert_true(l > e + 40);
    free(early);
    free(late);
}

static void test_deterministic_and_backends_agree(void **state)
{
    (void)state;
    size_t n = (size_t)W * H * 4;
    gs_sim_desc d = scene_desc(1);
    gs_render_settings os = settings("figure", "osmesa", W, H), egl = settings("figure", "egl", W, H);
    uint8_t *a = frame(&d, &os, T_FRAME_S), *b = frame(&d, &os, T_FRAME_S);
    assert_memory_equal(a, b, n);
    uint8_t *c = frame(&d, &egl, T_FRAME_S);
    assert_memory_equal(a, c, n);
    free(a);
    free(b);
    free(c);
}

/* With and without a heading target: both render; the panels differ (the
 * runs differ), the frame is complete either way. */
static void test_with_and_without_heading_target(void **state)
{
    (void)state;
    int x0 = panel_x();
    gs_sim_desc with = scene_desc(1), without = scene_desc(0);
    gs_render_settings fig = settings("figure", "", W, H);
    uint8_t *a = frame(&with, &fig, T_FRAME_S), *b = frame(&without, &fig, T_FRAME_S);
    assert_true(count_in_panels(a, x0, BLUE) >= 40);
    assert_true(count_in_panels(b, x0, BLUE) >= 40);
    assert_memory_not_equal(a, b, (size_t)W * H * 4);
    free(a);
    free(b);
}

/* A small preview: complete frame, white column with some trace in it. */
static void test_small_preview(void **state)
{
    (void)state;
    enum { SW = 320, SH = 180 };
    int x0 = panel_x_for(SW, SH);
    gs_sim_desc d = scene_desc(0);
    gs_render_settings fig = settings("figure", "", SW, SH);
    uint8_t *f = frame(&d, &fig, T_FRAME_S);
    long white = 0, traced = 0;
    for (int y = 0; y < SH; y++)
        for (int x = x0; x < SW; x++) {
            const uint8_t *p = f + ((size_t)y * SW + x) * 4;
            white += p[0] == 255 && p[1] == 255 && p[2] == 255;
            traced += p[2] > p[0] + 60 && p[1] > p[0] + 30; /* bluish, as the SG line */
        }
    assert_true(white > (long)(SW - x0) * SH / 2);
    assert_true(traced > 0);
    free(f);
}

static void test_unknown_layout(void **state)
{
    (void)state;
    gs_sim_desc d = scene_desc(0);
    gs_render_settings rs = settings("figures", "", W, H);
    uint8_t *px = malloc((size_t)W * H * 4);
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_render_scene_frame(&d, &rs, 1.0, px, &err), -1);
    assert_string_equal(err.key, "render.layout");
    assert_non_null(strstr(err.message, "figures"));
    free(px);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_view_left_panels_right),
        cmocka_unit_test(test_traces_grow_with_time),
        cmocka_unit_test(test_deterministic_and_backends_agree),
        cmocka_unit_test(test_with_and_without_heading_target),
        cmocka_unit_test(test_small_preview),
        cmocka_unit_test(test_unknown_layout),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
