/* test_sweep_report: the climate figures and `glidesim report --sweep` on a
 * synthetic sweep folder whose numbers are chosen by hand (2 x 2 bins), so
 * that what the page and the figures show can be checked against them:
 * - speed-map: the axes end at the bins' edges (Hs 0.1 .. 1.25 m, not
 *   padded below 0), the fastest bin is the ramp's bright end and the
 *   slowest its dark end; slack-map runs the ramp the other way (much
 *   slack is bad);
 * - climate-months: refused without a months table;
 * - the page: the yearly expectations, each bin's cell and the monthly
 *   table as climate.json has them, figures in three formats, exit 2 for a
 *   folder that is not a finished scatter sweep (nothing written). */
#define _POSIX_C_SOURCE 200809L
#include <cairo.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "cli_test_util.h"
#include "sweep_figures.h"

/* speeds 0.10 (Hs low, T short) 0.20 0.30 0.40 (Hs high, T long); slack
 * the other way round. */
static const char CLIMATE[] =
    "{\"sweep\": \"hand\", \"bins\": 4, \"cases_ok\": 8, \"cases_failed\": 0, \"weight_covered\": 1,\n"
    " \"speed_threshold_m_s\": 0.2, \"expected_sg_speed_m_s\": 0.25, "
    "\"probability_sg_speed_below_threshold\": 0.375,\n"
    " \"expected_slack_fraction\": 0.125, \"expected_tension_max_n\": 4321, \"snap_loads_per_day\": 17,\n"
    " \"annual_fatigue_damage\": null, \"by_bin\": [\n"
    "  {\"hs_m\": [0.1, 0.5], \"period_s\": [2, 4], \"weight\": 0.1, \"cases_ok\": 2, \"sg_speed_mean_m_s\": 0.1,"
    " \"sg_speed_seed_std_m_s\": 0.01, \"slack_fraction\": 0.4, \"tension_max_n\": 1000},\n"
    "  {\"hs_m\": [0.1, 0.5], \"period_s\": [4, 6], \"weight\": 0.2, \"cases_ok\": 2, \"sg_speed_mean_m_s\": 0.2,"
    " \"sg_speed_seed_std_m_s\": 0.02, \"slack_fraction\": 0.3, \"tension_max_n\": 2000},\n"
    "  {\"hs_m\": [0.5, 1.25], \"period_s\": [2, 4], \"weight\": 0.3, \"cases_ok\": 2, \"sg_speed_mean_m_s\": 0.3,"
    " \"sg_speed_seed_std_m_s\": 0.03, \"slack_fraction\": 0.2, \"tension_max_n\": 3000},\n"
    "  {\"hs_m\": [0.5, 1.25], \"period_s\": [4, 6], \"weight\": 0.4, \"cases_ok\": 2, \"sg_speed_mean_m_s\": 0.4,"
    " \"sg_speed_seed_std_m_s\": 0.04, \"slack_fraction\": 0.1, \"tension_max_n\": 4000}],\n"
    " \"by_month\": %s}\n";

static const char MONTHS[] =
    "{\"january\": {\"expected_sg_speed_m_s\": 0.211, \"probability_sg_speed_below_threshold\": 0.5, "
    "\"expected_slack_fraction\": 0.2}, \"february\": {}, \"march\": {}, \"april\": {}, \"may\": {}, \"june\": {}, "
    "\"july\": {}, \"august\": {}, \"september\": {}, \"october\": {}, \"november\": {}, "
    "\"december\": {\"expected_sg_speed_m_s\": 0.299}}";

static void write_folder(const char *dir, int months)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/climate.json", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, CLIMATE, months ? MONTHS : "null");
    fclose(f);
    snprintf(path, sizeof path, "%s/results.csv", dir);
    f = fopen(path, "w");
    assert_non_null(f);
    fputs("case_id,sea.hs_m,sea.peak_period_s,seed,weight,status,sg_speed_mean_m_s,message\n"
          "0000,0.3,3,1,0.1,ok,0.1,\n",
          f);
    fclose(f);
}

/* The viridis ends the maps use (plot/sweep_figures.c's ramp). */
static const double DARK[3] = {0.267, 0.005, 0.329}, BRIGHT[3] = {0.993, 0.906, 0.144};

/* Pixel of surface s at the data point (x, y) of info, as 0..1 RGB. */
static void pixel(cairo_surface_t *s, const gs_plot_info *in, double x, double y, double rgb[3])
{
    double px = in->area_x + (x - in->xmin) / (in->xmax - in->xmin) * in->area_w;
    double py = in->area_y + in->area_h - (y - in->ymin) / (in->ymax - in->ymin) * in->area_h;
    cairo_surface_flush(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    uint32_t v = *(const uint32_t *)(d + (int)py * stride + 4 * (int)px);
    rgb[0] = ((v >> 16) & 255) / 255.0;
    rgb[1] = ((v >> 8) & 255) / 255.0;
    rgb[2] = (v & 255) / 255.0;
}

static void expect_colour(const double got[3], const double want[3], const char *what)
{
    for (int i = 0; i < 3; i++)
        if (fabs(got[i] - want[i]) > 0.02)
            fail_msg("%s: colour (%.3f %.3f %.3f), expected (%.3f %.3f %.3f)", what, got[0], got[1], got[2], want[0],
                     want[1], want[2]);
}

static void draw(gs_sweep_figure fig, const char *dir, cairo_surface_t **s, gs_plot_info *info, gs_error *err,
                 int expect_rc)
{
    *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 500);
    cairo_t *cr = cairo_create(*s);
    gs_sweep_plot_desc d = {.figure = fig, .dir = dir, .info = info};
    assert_int_equal(gs_sweep_plot_draw(cr, 800, 500, &d, err), expect_rc);
    cairo_destroy(cr);
}

static void test_maps(void **state)
{
    (void)state;
    char dir[1024];
    cli_fresh_dir("sweep_report_maps", dir, sizeof dir);
    write_folder(dir, 0);
    cairo_surface_t *s;
    gs_plot_info in;
    gs_error err;
    memset(&in, 0, sizeof in);
    draw(GS_SWEEP_FIG_SPEED_MAP, dir, &s, &in, &err, 0);
    /* the axes at the bins' edges */
    assert_true(fabs(in.ymin - 0.1) < 1e-12 && fabs(in.ymax - 1.25) < 1e-12);
    assert_true(fabs(in.xmin - 2) < 1e-12 && fabs(in.xmax - 6) < 1e-12);
    double rgb[3];
    /* near a cell's corner, away from its centred text */
    pixel(s, &in, 5.8, 1.2, rgb);
    expect_colour(rgb, BRIGHT, "speed-map, fastest bin");
    pixel(s, &in, 2.2, 0.12, rgb);
    expect_colour(rgb, DARK, "speed-map, slowest bin");
    cairo_surface_destroy(s);

    draw(GS_SWEEP_FIG_SLACK_MAP, dir, &s, &in, &err, 0);
    pixel(s, &in, 2.2, 0.12, rgb); /* most slack: dark */
    expect_colour(rgb, DARK, "slack-map, most slack");
    pixel(s, &in, 5.8, 1.2, rgb);
    expect_colour(rgb, BRIGHT, "slack-map, least slack");
    cairo_surface_destroy(s);

    draw(GS_SWEEP_FIG_MONTHS, dir, &s, &in, &err, -1);
    assert_non_null(strstr(err.message, "no monthly weights"));
    cairo_surface_destroy(s);
}

static void test_report_page(void **state)
{
    (void)state;
    char dir[1024], out[1200];
    cli_fresh_dir("sweep_report_page", dir, sizeof dir);
    write_folder(dir, 1);
    snprintf(out, sizeof out, "%s/report", dir);
    const char *args[] = {"report", "--sweep", dir, "-q", NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    char *html = cli_read_in(out, "index.html", NULL);
    assert_non_null(html);
    static const char *const WANT[] = {
        "0.250 m/s",                     /* expected speed */
        "P(run-mean SG speed &lt; 0.20", /* the threshold */
        "<td>37.5 %</td>",               /* its probability */
        "<td>12.5 %</td>",               /* expected slack */
        "<td>4.32 kN</td>",              /* expected maximum tension */
        "<td>17</td>",                   /* snap loads per day */
        "<th class=\"l\">0.5&ndash;1.25</th>",
        "<b>0.400</b> &plusmn; 0.040<br>10.0 % slack<br>4.00 kN<br><span class=\"paper\">40.00 %</span>",
        "<b>0.100</b> &plusmn; 0.010<br>40.0 % slack<br>1.00 kN",
        "<td class=\"l\">January</td><td>0.211</td><td>50.0 %</td><td>20.0 %</td>",
        "figures/speed_map.png",
        "figures/slack_map.png",
        "figures/tension_map.png",
        "figures/climate_months.png",
    };
    for (size_t i = 0; i < sizeof WANT / sizeof WANT[0]; i++)
        if (!strstr(html, WANT[i])) fail_msg("index.html lacks '%s'", WANT[i]);
    free(html);
    static const char *const FILES[] = {"figures/speed_map.svg",   "figures/slack_map.pdf",
                                        "figures/tension_map.png", "figures/climate_months.png",
                                        "data/climate.json",       "data/results.csv"};
    for (size_t i = 0; i < sizeof FILES / sizeof FILES[0]; i++) {
        char p[1400];
        snprintf(p, sizeof p, "%s/%s", out, FILES[i]);
        if (!cli_path_exists(p)) fail_msg("no %s", p);
    }

    /* not a scatter sweep: exit 2, nothing written */
    char other[1024], out2[1200];
    cli_fresh_dir("sweep_report_none", other, sizeof other);
    snprintf(out2, sizeof out2, "%s/report", other);
    const char *bad[] = {"report", "--sweep", other, NULL};
    r = cli_run(NULL, bad);
    cli_expect_status(&r, 2);
    assert_non_null(strstr(r.err, "climate.json"));
    cli_result_free(&r);
    assert_false(cli_path_exists(out2));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_maps), cmocka_unit_test(test_report_page)};
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    gs_plot_shutdown(); /* the font caches, for the leak checker */
    return rc;
}
