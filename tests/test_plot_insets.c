/* test_plot_insets: the in-video panels. A record in memory becomes run
 * data with the CSV's units (checked against hand-converted values), and
 * the panels land inside the rectangle they are given: the frame around
 * and between them keeps its sentinel colour, each panel holds data. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "plot.h"
#include "record.h"

#define PI 3.14159265358979323846

/* 100 s of a slow right turn at 10 Hz: heading pi/2 at t = 50 s, a heading
 * target of 20 deg after t = 10 s. */
static void make_record(gs_record *rec)
{
    gs_record_init(rec);
    for (int i = 0; i <= 1000; i++) {
        gs_sample s;
        memset(&s, 0, sizeof s);
        double t = 0.1 * i, th = PI / 2 * t / 50.0;
        s.t_s = t;
        s.sg.north_m = 10 * sin(th);
        s.sg.east_m = 10 * (1 - cos(th));
        s.sg.down_m = 6.5;
        s.sg.heading_rad = th;
        s.sg.r_rad_s = PI / 100.0;
        s.sf = s.sg;
        s.sf.down_m = 0.1 * sin(t);
        s.sf.north_m += 0.5;
        s.rudder_rad = 20 * PI / 180;
        s.tension_n = 200 + 50 * sin(t);
        s.heading_target_rad = t >= 10 ? 20 * PI / 180 : NAN;
        gs_record_push(rec, &s);
    }
}

static void test_from_record(void **state)
{
    (void)state;
    gs_record rec;
    make_record(&rec);
    gs_run_data r;
    gs_error err = {0};
    assert_int_equal(gs_run_data_from_record(&r, &rec, "live", &err), 0);
    assert_int_equal(r.n, 1001);
    assert_string_equal(r.name, "live");
    assert_float_equal(r.col[GS_COL_SG_HEADING][500], 90.0, 1e-9);
    assert_float_equal(r.col[GS_COL_SG_R][500], 1.8, 1e-12); /* pi/100 rad/s */
    assert_float_equal(r.col[GS_COL_RUDDER][0], 20.0, 1e-12);
    assert_float_equal(r.col[GS_COL_SG_EAST][500], 10.0, 1e-9);
    assert_true(isnan(r.col[GS_COL_HEADING_TARGET][50]));
    assert_float_equal(r.col[GS_COL_HEADING_TARGET][200], 20.0, 1e-12);
    assert_true(r.has_heading_target);
    gs_run_data_free(&r);

    gs_record empty;
    gs_record_init(&empty);
    assert_int_equal(gs_run_data_from_record(&r, &empty, "x", &err), -1);
    gs_record_free(&rec);
}

static uint32_t pixel(cairo_surface_t *s, int x, int y)
{
    const unsigned char *d = cairo_image_surface_get_data(s);
    return *(const uint32_t *)(d + (size_t)y * (size_t)cairo_image_surface_get_stride(s) + 4 * (size_t)x);
}

static void test_panels_in_their_rectangle(void **state)
{
    (void)state;
    gs_record rec;
    make_record(&rec);
    gs_run_data r;
    gs_error err = {0};
    assert_int_equal(gs_run_data_from_record(&r, &rec, "live", &err), 0);

    const int W = 1280, H = 720, X0 = 860, Y0 = 20, PW = 400, PH = 680;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 0, 1); /* sentinel: magenta */
    cairo_paint(cr);
    gs_plot_info infos[3];
    gs_plot_insets_desc d = {.run = &r, .t_s = 50.0, .gap = 10, .infos = infos};
    assert_int_equal(gs_plot_insets_draw(cr, X0, Y0, PW, PH, &d, &err), 0);
    cairo_destroy(cr);
    cairo_surface_flush(s);

    const uint32_t MAGENTA = 0xFF00FF;
    double ph = (PH - 2 * 10.0) / 3;
    long outside_changed = 0, gap_changed = 0;
    for (int y = 0; y < H; y += 2)
        for (int x = 0; x < W; x += 2) {
            uint32_t p = pixel(s, x, y) & 0xFFFFFF;
            int in_rect = x >= X0 && x < X0 + PW && y >= Y0 && y < Y0 + PH;
            if (!in_rect && p != MAGENTA) outside_changed++;
            double yy = y - Y0;
            int in_gap = in_rect && ((yy > ph + 1 && yy < ph + 9) || (yy > 2 * ph + 11 && yy < 2 * ph + 19));
            if (in_gap && p != MAGENTA) gap_changed++;
        }
    assert_int_equal(outside_changed, 0);
    assert_int_equal(gap_changed, 0);

    /* each panel painted its box and drew its data; the plot areas sit in
     * the panel (panel coordinates) */
    for (int i = 0; i < 3; i++) {
        assert_true(infos[i].n_data_paths >= 1);
        assert_true(infos[i].area_x > 0 && infos[i].area_x + infos[i].area_w < PW);
        assert_true(infos[i].area_y > 0 && infos[i].area_y + infos[i].area_h < ph);
        int cx = X0 + PW / 2, cy = Y0 + (int)(i * (ph + 10) + ph / 2);
        assert_true((pixel(s, cx, cy) & 0xFFFFFF) != MAGENTA);
    }
    /* axes from the whole run although only half is drawn: the trajectory
     * reaches xi = 10 m at t = 100 s only */
    assert_true(infos[0].ymax >= 10.5);
    /* heading axis covers the whole run's 0..180 deg */
    assert_true(infos[1].ymax >= 180.0);
    cairo_surface_destroy(s);

    /* from frame to frame the axes and the legend stay where they are */
    gs_plot_info early[3], late[3];
    cairo_surface_t *s2 = cairo_image_surface_create(CAIRO_FORMAT_RGB24, PW, PH);
    cr = cairo_create(s2);
    gs_plot_insets_desc de = {.run = &r, .t_s = 5.0, .infos = early};
    gs_plot_insets_desc dl = {.run = &r, .t_s = 95.0, .infos = late};
    assert_int_equal(gs_plot_insets_draw(cr, 0, 0, PW, PH, &de, &err), 0);
    assert_int_equal(gs_plot_insets_draw(cr, 0, 0, PW, PH, &dl, &err), 0);
    cairo_destroy(cr);
    cairo_surface_destroy(s2);
    for (int i = 0; i < 3; i++) {
        assert_float_equal(early[i].xmin, late[i].xmin, 0);
        assert_float_equal(early[i].ymax, late[i].ymax, 0);
        assert_int_equal(early[i].has_legend, late[i].has_legend);
        assert_float_equal(early[i].legend_x, late[i].legend_x, 0);
        assert_float_equal(early[i].legend_y, late[i].legend_y, 0);
    }
    gs_run_data_free(&r);
    gs_record_free(&rec);
    gs_plot_shutdown();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_from_record),
        cmocka_unit_test(test_panels_in_their_rectangle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
