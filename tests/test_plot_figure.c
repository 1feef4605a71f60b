/* test_plot_figure: what the figures contain. The runs are synthetic
 * circles and heading responses with known extents; the checks read the
 * written files (SVG paths and glyphs, PNG IHDR, PDF MediaBox) and the draw's
 * gs_plot_info, and compare with numbers worked out from the fixture. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include <zlib.h>

#include "plot.h"
#include "test_plot_fixture.h"

typedef struct fx {
    char *tmp;
    gs_run_data a, b, h; /* circles R 20 m / 12 m, a heading-control run */
} fx;

static int setup(void **state)
{
    fx *f = calloc(1, sizeof *f);
    f->tmp = fixture_tmpdir();
    char dir[600];
    gs_error err = {0};
    fixture_desc da = {.radius_m = 20, .period_s = 100, .duration_s = 100};
    fixture_desc db = {.radius_m = 12, .period_s = 60, .duration_s = 200};
    fixture_desc dh = {
        .heading_control = 1, .target_deg = 20, .duration_s = 300, .sg_mae_deg = 1.23, .sf_mae_deg = 2.5};
    snprintf(dir, sizeof dir, "%s/A", f->tmp);
    fixture_write(dir, &da);
    if (gs_run_data_load(&f->a, dir, &err)) return -1;
    snprintf(dir, sizeof dir, "%s/B", f->tmp);
    fixture_write(dir, &db);
    if (gs_run_data_load(&f->b, dir, &err)) return -1;
    snprintf(dir, sizeof dir, "%s/H", f->tmp);
    fixture_write(dir, &dh);
    if (gs_run_data_load(&f->h, dir, &err)) return -1;
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fx *f = *state;
    gs_run_data_free(&f->a);
    gs_run_data_free(&f->b);
    gs_run_data_free(&f->h);
    fixture_rm_rf(f->tmp);
    free(f->tmp);
    free(f);
    gs_plot_shutdown();
    return 0;
}

static int has_text(const gs_plot_info *in, const char *role, const char *text)
{
    for (int i = 0; i < in->n_texts; i++)
        if (!strcmp(in->texts[i].role, role) && !strcmp(in->texts[i].text, text)) return 1;
    return 0;
}

/* Characters (UTF-8 code points) of every text drawn; cairo emits a glyph
 * for spaces too. */
static long drawn_chars(const gs_plot_info *in)
{
    long n = 0;
    for (int i = 0; i < in->n_texts; i++)
        for (const unsigned char *c = (const unsigned char *)in->texts[i].text; *c; c++)
            if ((*c & 0xC0) != 0x80) n++;
    return n;
}

static long count_substr(const char *s, const char *sub)
{
    long n = 0;
    for (const char *p = strstr(s, sub); p; p = strstr(p + 1, sub)) n++;
    return n;
}

/* One stroked SVG path: its vertices in drawing units and whether dashed. */
typedef struct svg_path {
    int n;
    double *x, *y;
    int dashed;
} svg_path;

/* Stroked SVG paths of a colour (cairo writes "stroke:rgb(R%,G%,B%);")
 * with at least min_vertices vertices, up to max. Caller frees x, y. */
static int svg_paths_of_color(const char *svg, const char *rgb, int min_vertices, svg_path *out, int max)
{
    char key[96];
    snprintf(key, sizeof key, "stroke:%s;", rgb);
    int n = 0;
    for (const char *p = strstr(svg, "<path"); p && n < max; p = strstr(p + 1, "<path")) {
        const char *end = strstr(p, "/>");
        const char *st = strstr(p, key);
        const char *d = strstr(p, " d=\"");
        if (!end || !st || st > end || !d || d > end) continue;
        long cap = 0;
        for (const char *q = d; q < end; q++) cap += (*q == 'M' || *q == 'L');
        if (cap < min_vertices) continue;
        svg_path *sp = &out[n++];
        sp->x = malloc((size_t)cap * sizeof(double));
        sp->y = malloc((size_t)cap * sizeof(double));
        sp->n = 0;
        const char *da = strstr(p, "stroke-dasharray");
        sp->dashed = da && da < end;
        for (const char *q = d + 4; q < end && sp->n < cap;) {
            char op;
            double x, y;
            int used = 0;
            if (sscanf(q, " %c %lf %lf%n", &op, &x, &y, &used) != 3 || (op != 'M' && op != 'L')) break;
            sp->x[sp->n] = x;
            sp->y[sp->n] = y;
            sp->n++;
            q += used;
        }
    }
    return n;
}

static void svg_paths_free(svg_path *p, int n)
{
    for (int i = 0; i < n; i++) {
        free(p[i].x);
        free(p[i].y);
    }
}

/* Drawing units back to data units with the axis transform the draw reported. */
static void to_data(const gs_plot_info *in, double px, double py, double *x, double *y)
{
    *x = in->xmin + (px - in->area_x) / in->area_w * (in->xmax - in->xmin);
    *y = in->ymin + (1 - (py - in->area_y) / in->area_h) * (in->ymax - in->ymin);
}

/* Largest distance of a path's vertices from a circle (centre cx, cy,
 * radius r, data units), and the largest x reached. */
static double circle_misfit(const gs_plot_info *in, const svg_path *p, double cx, double cy, double r, double *xmax)
{
    double worst = 0;
    *xmax = -INFINITY;
    for (int i = 0; i < p->n; i++) {
        double x, y;
        to_data(in, p->x[i], p->y[i], &x, &y);
        worst = fmax(worst, fabs(hypot(x - cx, y - cy) - r));
        *xmax = fmax(*xmax, x);
    }
    return worst;
}

static char *write_and_read(fx *f, const char *name, const gs_plot_file_desc *fd, const gs_plot_desc *d, size_t *len)
{
    char path[700];
    gs_error err = {0};
    snprintf(path, sizeof path, "%s/%s", f->tmp, name);
    if (gs_plot_write(path, fd, d, &err)) {
        char m[1400];
        gs_error_format(&err, m, sizeof m);
        fail_msg("gs_plot_write %s: %s", name, m);
    }
    return fixture_read(path, len);
}

/* Two runs overlaid: both runs' data lines are in the SVG with every sample,
 * the legend holds both labels, the axes are labelled eta and xi. */
static void test_two_run_overlay_svg(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[2] = {&f->a, &f->b};
    const char *labels[2] = {"Condition A", "Condition B"};
    gs_plot_info info;
    gs_plot_desc d = {.figure = GS_FIG_TRAJECTORY,
                      .runs = runs,
                      .n_runs = 2,
                      .labels = labels,
                      .info = &info,
                      .title = "Turning <A> & <B>"};
    char *svg = write_and_read(f, "overlay.svg", NULL, &d, NULL);
    assert_true(has_text(&info, "title", "Turning <A> & <B>")); /* plain text, not markup */
    assert_non_null(svg);

    /* run colours: Okabe-Ito blue #0072B2 (A) and vermillion #D55E00 (B).
     * Each run has two long data paths, SG solid and SF dashed; cairo drops
     * repeated points, so compare geometry, not vertex counts: every SG
     * vertex lies on the fixture's circle (A: centre eta 20, xi 0, R 20;
     * B: R 12) and the path reaches the far side (eta = 2R). */
    const struct {
        const char *rgb;
        double r;
    } RUNS[2] = {{"rgb(0%,44.7%,69.8%)", 20}, {"rgb(83.5%,36.9%,0%)", 12}};
    for (int k = 0; k < 2; k++) {
        svg_path p[8];
        int np = svg_paths_of_color(svg, RUNS[k].rgb, 100, p, 8);
        assert_int_equal(np, 2);
        int solid = p[0].dashed ? 1 : 0;
        assert_true(p[1 - solid].dashed && !p[solid].dashed);
        double xmax;
        /* 0.05 m: the drawing coordinates are rounded to 1/256 pt */
        double misfit = circle_misfit(&info, &p[solid], RUNS[k].r, 0, RUNS[k].r, &xmax);
        if (misfit > 0.05) fail_msg("run %d: SG path is %.3f m off its circle", k, misfit);
        assert_float_equal(xmax, 2 * RUNS[k].r, 0.05);
        /* SF: the same circle shifted by (+0.1 east, +0.8 north) */
        misfit = circle_misfit(&info, &p[1 - solid], RUNS[k].r + 0.1, 0.8, RUNS[k].r, &xmax);
        if (misfit > 0.05) fail_msg("run %d: SF path is %.3f m off its circle", k, misfit);
        svg_paths_free(p, np);
    }
    assert_int_equal(info.n_data_paths, 4);

    assert_true(has_text(&info, "legend", "Condition A"));
    assert_true(has_text(&info, "legend", "Condition B"));
    assert_true(has_text(&info, "xlabel", "\xce\xb7 (m)")); /* η (m) */
    assert_true(has_text(&info, "ylabel", "\xce\xbe (m)")); /* ξ (m) */

    /* the text really is in the SVG: cairo writes each glyph as a <use> of
     * a glyph symbol, one per character drawn */
    assert_int_equal(count_substr(svg, "<use xlink:href=\"#glyph"), drawn_chars(&info));
    free(svg);
}

/* Trajectory axes: equal scaling, the circles inside, legend off the data.
 * The fixture's extents: A's SG covers eta 0..40, xi -20..20; SF is offset
 * by (+0.8 north, +0.1 east). */
static void test_trajectory_axes(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[2] = {&f->a, &f->b};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_TRAJECTORY, .runs = runs, .n_runs = 2, .info = &in};
    free(write_and_read(f, "traj.svg", NULL, &d, NULL));
    double kx = (in.xmax - in.xmin) / in.area_w, ky = (in.ymax - in.ymin) / in.area_h;
    assert_float_equal(kx, ky, 1e-9 * kx);
    assert_true(in.xmin <= 0 && in.xmax >= 40.1);
    assert_true(in.ymin <= -20 && in.ymax >= 20.8);
    /* not absurdly loose either: the wider span fills the plot within the
     * 5 % padding on each side */
    assert_true((in.xmax - in.xmin) <= 40.1 * 1.11 || (in.ymax - in.ymin) <= 40.8 * 1.11);

    /* legend off the data, checked independently: map every sample with the
     * axis transform reported and look for one inside the legend box */
    assert_true(in.has_legend);
    assert_int_equal(in.legend_points_covered, 0);
    const gs_run_data *rr[2] = {&f->a, &f->b};
    for (int k = 0; k < 2; k++)
        for (size_t i = 0; i < rr[k]->n; i++) {
            double e[2] = {rr[k]->col[GS_COL_SG_EAST][i], rr[k]->col[GS_COL_SF_EAST][i]};
            double n[2] = {rr[k]->col[GS_COL_SG_NORTH][i], rr[k]->col[GS_COL_SF_NORTH][i]};
            for (int j = 0; j < 2; j++) {
                double px = in.area_x + (e[j] - in.xmin) / (in.xmax - in.xmin) * in.area_w;
                double py = in.area_y + (1 - (n[j] - in.ymin) / (in.ymax - in.ymin)) * in.area_h;
                if (px >= in.legend_x && px <= in.legend_x + in.legend_w && py >= in.legend_y &&
                    py <= in.legend_y + in.legend_h)
                    fail_msg("sample %zu of run %d lies under the legend", i, k);
            }
        }
    assert_true(in.legend_x >= in.area_x && in.legend_x + in.legend_w <= in.area_x + in.area_w);
}

/* A fast sine fills every corner of the axes: the legend must go above the
 * plot area instead of over the data. */
static void test_legend_outside_when_full(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[2] = {&f->a, &f->b};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_SURGE_SPEED, .runs = runs, .n_runs = 2, .info = &in};
    free(write_and_read(f, "full.svg", NULL, &d, NULL));
    assert_true(in.has_legend);
    assert_true(in.legend_outside);
    assert_true(in.legend_y + in.legend_h <= in.area_y + 1e-9);
    assert_true(in.legend_y >= 0);
    assert_true(has_text(&in, "legend", "A"));
    assert_true(has_text(&in, "legend", "B"));
}

/* Time-series axes: ticks cover the data; heading is unwrapped (run B turns
 * 200/60 = 3.33 times, so its SG heading runs 0..1200 deg, not 0..360). */
static void test_heading_unwrapped(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[1] = {&f->b};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_HEADING, .runs = runs, .n_runs = 1, .info = &in};
    free(write_and_read(f, "heading.svg", NULL, &d, NULL));
    /* the ticks cover the data with room to spare (the SF heading wobbles
     * 3 deg either side of the SG's 0..1200), and at most one step of the
     * 200-deg grid lies beyond the padded data */
    assert_true(in.ymax >= 1203.0 + 0.02 * (in.ymax - in.ymin));
    assert_true(in.ymin <= -3.0 - 0.02 * (in.ymax - in.ymin) && in.ymin >= -250.0);
    assert_float_equal(in.xmin, 0, 0);
    assert_float_equal(in.xmax, 200, 1e-9);
    assert_true(has_text(&in, "legend", "SG"));
    assert_true(has_text(&in, "legend", "SF"));
    assert_false(has_text(&in, "legend",
                          "Target \xcf\x88"
                          "d")); /* no target in a turning run */
}

static void test_heading_error_mae(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[1] = {&f->h};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_HEADING_ERROR, .runs = runs, .n_runs = 1, .info = &in};
    free(write_and_read(f, "herr.svg", NULL, &d, NULL));
    /* summary.json's values, printed in the legend */
    assert_true(has_text(&in, "legend", "SG, MAE 1.23\xc2\xb0"));
    assert_true(has_text(&in, "legend", "SF, MAE 2.50\xc2\xb0"));
    /* the error starts at -20 deg (heading 0, target 20) */
    assert_true(in.ymin <= -20.0);

    /* heading with target: the target line is drawn and in the legend */
    d.figure = GS_FIG_HEADING;
    free(write_and_read(f, "htgt.svg", NULL, &d, NULL));
    assert_true(has_text(&in, "legend",
                         "Target \xcf\x88"
                         "d"));
    assert_int_equal(in.n_data_paths, 2);

    /* heading-error of a run without a target is an input error */
    const gs_run_data *turn[1] = {&f->a};
    d.figure = GS_FIG_HEADING_ERROR;
    d.runs = turn;
    gs_error err = {0};
    char path[700];
    snprintf(path, sizeof path, "%s/none.svg", f->tmp);
    assert_int_equal(gs_plot_write(path, NULL, &d, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_null(fopen(path, "rb")); /* nothing half-written */
}

/* A time window cuts data and axes; the MAE is then recomputed over the
 * window (summary.json's is for the whole run). Reference: the fixture's
 * closed form, SG error = -20 exp(-t/15) + 1.5 sin(0.3 t), averaged in
 * absolute value over the same 0.1 s samples. */
static void test_time_window(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[1] = {&f->h};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_HEADING_ERROR,
                      .runs = runs,
                      .n_runs = 1,
                      .info = &in,
                      .window = 1,
                      .t_min_s = 100,
                      .t_max_s = 300};
    free(write_and_read(f, "win.svg", NULL, &d, NULL));
    assert_float_equal(in.xmin, 100, 1e-9);
    assert_float_equal(in.xmax, 300, 1e-9);
    double sum = 0;
    int k = 0;
    for (int i = 1000; i <= 3000; i++, k++) {
        double t = 0.1 * i;
        sum += fabs(-20 * exp(-t / 15.0) + 1.5 * sin(0.3 * t));
    }
    char want[64];
    snprintf(want, sizeof want, "SG, MAE %.2f\xc2\xb0", sum / k);
    if (!has_text(&in, "legend", want)) fail_msg("legend lacks '%s'", want);
    assert_false(has_text(&in, "legend", "SG, MAE 1.23\xc2\xb0"));

    /* a window with no samples is an input error */
    d.t_min_s = 400;
    d.t_max_s = 500;
    gs_error err = {0};
    char path[700];
    snprintf(path, sizeof path, "%s/empty.svg", f->tmp);
    assert_int_equal(gs_plot_write(path, NULL, &d, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
}

static void test_same_input_same_svg(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[2] = {&f->a, &f->b};
    for (int fig = 0; fig < GS_FIG_COUNT; fig++) {
        /* the cable figures have their own test (test_umbilical_figures) */
        if (fig == GS_FIG_HEADING_ERROR || gs_plot_figure_needs_cable((gs_plot_figure)fig)) continue;
        gs_plot_desc d = {.figure = (gs_plot_figure)fig, .runs = runs, .n_runs = 2, .title = "Run <A> & B"};
        size_t n1, n2;
        char *s1 = write_and_read(f, "same1.svg", NULL, &d, &n1);
        char *s2 = write_and_read(f, "same2.svg", NULL, &d, &n2);
        assert_int_equal(n1, n2);
        assert_memory_equal(s1, s2, n1);
        free(s1);
        free(s2);
    }
    /* PDF too: the creation date is fixed */
    gs_plot_desc d = {.figure = GS_FIG_TENSION, .runs = runs, .n_runs = 2};
    size_t n1, n2;
    char *p1 = write_and_read(f, "same1.pdf", NULL, &d, &n1);
    char *p2 = write_and_read(f, "same2.pdf", NULL, &d, &n2);
    assert_int_equal(n1, n2);
    assert_memory_equal(p1, p2, n1);
    free(p1);
    free(p2);
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* PNG pixels = mm / 25.4 * dpi; PDF MediaBox = mm * 72 / 25.4 points. */
static void test_file_sizes(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[1] = {&f->a};
    gs_plot_desc d = {.figure = GS_FIG_SURGE_SPEED, .runs = runs, .n_runs = 1};
    const struct {
        double w, h, dpi;
        int wpx, hpx;
    } CASES[] = {
        {0, 0, 0, 1260, 787}, /* defaults: 160 x 100 mm at 200 dpi */
        {80, 60, 150, 472, 354},
        {60, 40, 100, 236, 157}, /* 236.2 x 157.5 px, rounded */
    };
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++) {
        gs_plot_file_desc fd = {CASES[i].w, CASES[i].h, CASES[i].dpi};
        size_t len;
        unsigned char *png = (unsigned char *)write_and_read(f, "size.png", &fd, &d, &len);
        assert_true(len > 33);
        assert_memory_equal(png, "\x89PNG\r\n\x1a\n", 8);
        assert_memory_equal(png + 12, "IHDR", 4);
        assert_int_equal(be32(png + 16), CASES[i].wpx);
        assert_int_equal(be32(png + 20), CASES[i].hpx);
        /* the resolution is recorded (pHYs, pixels per metre) so documents
         * import the figure at its size; CRC checked with zlib's crc32 */
        const unsigned char *ph = png + 33;
        assert_int_equal(be32(ph), 9);
        assert_memory_equal(ph + 4, "pHYs", 4);
        double dpi = CASES[i].dpi > 0 ? CASES[i].dpi : 200;
        assert_int_equal(be32(ph + 8), (uint32_t)lround(dpi / 0.0254));
        assert_int_equal(be32(ph + 12), (uint32_t)lround(dpi / 0.0254));
        assert_int_equal(ph[16], 1);
        assert_int_equal(be32(ph + 17), (uint32_t)crc32(0, ph + 4, 13));
        free(png);
    }
    gs_plot_file_desc fd = {120, 80, 0};
    size_t pdf_len;
    char *pdf = write_and_read(f, "size.pdf", &fd, &d, &pdf_len);
    /* the PDF has binary streams (NUL bytes): search by length */
    const char *mb = NULL;
    for (size_t i = 0; i + 11 < pdf_len && !mb; i++)
        if (!memcmp(pdf + i, "/MediaBox [", 11)) mb = pdf + i;
    assert_non_null(mb);
    double x0, y0, x1, y1;
    assert_int_equal(sscanf(mb, "/MediaBox [ %lf %lf %lf %lf", &x0, &y0, &x1, &y1), 4);
    assert_float_equal(x1 - x0, 120 * 72 / 25.4, 0.01);
    assert_float_equal(y1 - y0, 80 * 72 / 25.4, 0.01);
    free(pdf);
    char *svg = write_and_read(f, "size.svg", &fd, &d, NULL);
    double w, h;
    const char *ws = strstr(svg, "width=\"");
    assert_non_null(ws);
    assert_int_equal(sscanf(ws, "width=\"%lfpt\" height=\"%lfpt\"", &w, &h), 2);
    assert_float_equal(w, 120 * 72 / 25.4, 0.01);
    assert_float_equal(h, 80 * 72 / 25.4, 0.01);
    free(svg);
}

/* Every figure draws for its kind of run, with axis labels carrying units. */
/* Eight runs overlaid in the busiest figure: every run's tracks and all
 * five instants of each are drawn (nothing silently dropped). */
static void test_eight_runs_vertical(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[8];
    for (int i = 0; i < 8; i++) runs[i] = (i % 2) ? &f->a : &f->b;
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_VERTICAL, .runs = runs, .n_runs = 8, .info = &in};
    char *svg = write_and_read(f, "eight.svg", NULL, &d, NULL);
    assert_int_equal(in.n_data_paths, 16);
    /* cables: 8 runs x 5 instants, drawn in dark grey rgb(20%,20%,20%) */
    long cables = 0;
    for (const char *p = strstr(svg, "stroke:rgb(20%,20%,20%)"); p; p = strstr(p + 1, "stroke:rgb(20%,20%,20%)"))
        cables++;
    assert_int_equal(cables, 8 * 5 + 1); /* + the legend's swatch */
    free(svg);
}

static void test_every_figure(void **state)
{
    fx *f = *state;
    const char *ylabels[GS_FIG_COUNT] = {
        "\xce\xbe (m)",
        "Depth \xce\xb6 (m)",
        "Heading \xcf\x88 (deg)",
        "Yaw rate r (deg/s)",
        "Surge speed u (m/s)",
        "Sway speed v (m/s)",
        "Rudder angle \xce\xb4 (deg)",
        "Umbilical tension T (N)",
        ("Heading error \xcf\x88 \xe2\x88\x92 \xcf\x88"
         "d (deg)"), /* split so the hex escape ends before the d */
    };
    for (int fig = 0; fig < GS_FIG_COUNT; fig++) {
        if (gs_plot_figure_needs_cable((gs_plot_figure)fig)) continue; /* test_umbilical_figures */
        const gs_run_data *runs[1] = {fig == GS_FIG_HEADING_ERROR ? &f->h : &f->a};
        gs_plot_info in;
        gs_plot_desc d = {.figure = (gs_plot_figure)fig, .runs = runs, .n_runs = 1, .info = &in};
        free(write_and_read(f, "every.svg", NULL, &d, NULL));
        if (!has_text(&in, "ylabel", ylabels[fig]))
            fail_msg("%s: no y label '%s'", gs_plot_figure_name(fig), ylabels[fig]);
        assert_true(in.n_data_paths >= 1);
        /* the plot area sits inside the figure */
        assert_true(in.area_x > 0 && in.area_y > 0);
        assert_true(in.area_x + in.area_w < 160 * 72 / 25.4);
        assert_true(in.area_y + in.area_h < 100 * 72 / 25.4);
        /* every label inside the figure too */
        for (int i = 0; i < in.n_texts; i++) {
            const gs_plot_text *t = &in.texts[i];
            if (t->x < 0 || t->y < 0 || t->x + t->w > 160 * 72 / 25.4 + 1e-6 || t->y + t->h > 100 * 72 / 25.4 + 1e-6)
                fail_msg("%s: text '%s' outside the figure", gs_plot_figure_name(fig), t->text);
        }
    }
}

/* Drawing only up to a time (the video insets) keeps the axes of the whole
 * run, so the panel does not jump from frame to frame. */
static void test_until_keeps_axes(void **state)
{
    fx *f = *state;
    const gs_run_data *runs[1] = {&f->b};
    gs_plot_info full, part;
    gs_plot_desc d = {.figure = GS_FIG_TRAJECTORY, .runs = runs, .n_runs = 1, .info = &full};
    free(write_and_read(f, "u1.svg", NULL, &d, NULL));
    d.info = &part;
    d.until = 1;
    d.until_s = 20;
    size_t n1;
    char *svg = write_and_read(f, "u2.svg", NULL, &d, &n1);
    assert_float_equal(full.xmin, part.xmin, 0);
    assert_float_equal(full.ymax, part.ymax, 0);
    /* B turns once in 60 s: by 20 s the SG has come a third of the way
     * round, so the drawn track ends at eta = R (1 - cos 120 deg) = 18 m,
     * short of the full circle's 24 m. */
    svg_path p[4];
    int np = svg_paths_of_color(svg, "rgb(0%,44.7%,69.8%)", 50, p, 4);
    int solid = -1;
    for (int i = 0; i < np; i++)
        if (!p[i].dashed) solid = i;
    assert_true(solid >= 0);
    double xmax;
    assert_true(circle_misfit(&part, &p[solid], 12, 0, 12, &xmax) < 0.05);
    assert_float_equal(xmax, 18.0, 0.05);
    svg_paths_free(p, np);
    free(svg);
}

/* ---- data inside the frame ---------------------------------------------- */

/* Draws a figure into a recording surface (no file) and returns its info. */
static void draw_info(const gs_plot_desc *in_d, gs_plot_info *info)
{
    gs_plot_desc d = *in_d;
    d.info = info;
    cairo_surface_t *s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
    cairo_t *cr = cairo_create(s);
    gs_error err = {0};
    if (gs_plot_draw(cr, 160 * 72 / 25.4, 100 * 72 / 25.4, &d, &err)) {
        char m[1400];
        gs_error_format(&err, m, sizeof m);
        fail_msg("gs_plot_draw: %s", m);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

/* Where data lands in drawing units, by the axis transform the draw reported. */
static double frame_px(const gs_plot_info *in, double x)
{
    return in->area_x + (x - in->xmin) / (in->xmax - in->xmin) * in->area_w;
}

static double frame_py(const gs_plot_info *in, double y)
{
    double t = (y - in->ymin) / (in->ymax - in->ymin);
    return in->y_down ? in->area_y + t * in->area_h : in->area_y + (1 - t) * in->area_h;
}

/* Fails unless every finite point lies at least frac of the plot area's
 * height (and, with check_x, width) inside the frame. */
static void assert_inside_frame(const gs_plot_info *in, const double *x, const double *y, size_t n, int check_x,
                                double frac, const char *what)
{
    double my = frac * in->area_h, mx = frac * in->area_w;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) continue;
        double py = frame_py(in, y[i]), px = frame_px(in, x[i]);
        if (py < in->area_y + my || py > in->area_y + in->area_h - my)
            fail_msg("%s: point %zu (y = %g) is %.2f pt from the frame on an axis %g..%g (%.1f pt high)", what, i, y[i],
                     fmin(py - in->area_y, in->area_y + in->area_h - py), in->ymin, in->ymax, in->area_h);
        if (check_x && (px < in->area_x + mx || px > in->area_x + in->area_w - mx))
            fail_msg("%s: point %zu (x = %g) is %.2f pt from the frame on an axis %g..%g", what, i, x[i],
                     fmin(px - in->area_x, in->area_x + in->area_w - px), in->xmin, in->xmax);
    }
}

/* The axes pad the data before choosing ticks (5 % of the data span each
 * side, then out to the next tick), so no sample runs along the frame.
 * Rounding out to a coarse tick can make the axis up to about 1.6 times
 * the padded span, so the margin is smaller than 5 % of the axis: a
 * brute-force search over ranges and tick counts (3..10 steps) puts the
 * worst case at 3.04 %, so 3 % is the bound asserted. The
 * ranges: the turning runs' piecewise-constant rudder (+20 deg for 100 s,
 * then -50 deg; it used to draw as a bare box), a yaw rate of -59.9..63
 * and a heading-control rudder peaking at 39.8 (both used to touch the
 * -60 and 40 frame lines), a range near the worst case, tiny and offset
 * ranges, and a constant. */
static void test_data_inside_frame(void **state)
{
    fx *f = *state;
    static const struct {
        double lo, hi;
        int steps;
    } RANGES[] = {
        {20, -50, 1},       {-59.9, 63, 0},    {-19.5, 39.8, 0}, {0, 100, 0},  {45.2277, 49.779, 0},
        {-0.001, 0.002, 0}, {1000, 1000.5, 0}, {20, 20, 0},      {0, 6337, 0}, {-2.5, 2.5, 1},
    };
    gs_run_data run = f->b; /* shallow: only the rudder column is replaced */
    double *y = malloc(run.n * sizeof *y);
    const double *t = run.col[GS_COL_T];
    for (size_t k = 0; k < sizeof RANGES / sizeof RANGES[0]; k++) {
        for (size_t i = 0; i < run.n; i++) {
            double s = t[i] / t[run.n - 1];
            y[i] = RANGES[k].steps
                       ? (t[i] < 100 ? RANGES[k].lo : RANGES[k].hi)
                       : RANGES[k].lo + (RANGES[k].hi - RANGES[k].lo) * 0.5 * (1 - cos(7 * s * 3.14159265358979));
        }
        run.col[GS_COL_RUDDER] = y;
        const gs_run_data *runs[1] = {&run};
        gs_plot_info in;
        gs_plot_desc d = {.figure = GS_FIG_RUDDER, .runs = runs, .n_runs = 1};
        draw_info(&d, &in);
        char what[64];
        snprintf(what, sizeof what, "rudder %g..%g", RANGES[k].lo, RANGES[k].hi);
        assert_inside_frame(&in, t, y, run.n, 0, 0.03, what);
        /* the ticks still cover the data and are the limits */
        assert_true(in.ymin <= fmin(RANGES[k].lo, RANGES[k].hi) && in.ymax >= fmax(RANGES[k].lo, RANGES[k].hi));
    }
    free(y);

    /* the plane figures pad both axes (trajectory with equal scales) */
    const gs_run_data *runs[2] = {&f->a, &f->b};
    for (int fig = 0; fig < 2; fig++) {
        gs_plot_info in;
        gs_plot_desc d = {.figure = fig ? GS_FIG_VERTICAL : GS_FIG_TRAJECTORY, .runs = runs, .n_runs = 2};
        draw_info(&d, &in);
        for (int r = 0; r < 2; r++) {
            const gs_run_data *rd = runs[r];
            if (fig) {
                assert_inside_frame(&in, rd->col[GS_COL_SG_NORTH], rd->col[GS_COL_SG_DOWN], rd->n, 1, 0.03,
                                    "vertical SG");
                assert_inside_frame(&in, rd->col[GS_COL_SF_NORTH], rd->col[GS_COL_SF_DOWN], rd->n, 1, 0.03,
                                    "vertical SF");
            } else {
                assert_inside_frame(&in, rd->col[GS_COL_SG_EAST], rd->col[GS_COL_SG_NORTH], rd->n, 1, 0.03,
                                    "trajectory SG");
                assert_inside_frame(&in, rd->col[GS_COL_SF_EAST], rd->col[GS_COL_SF_NORTH], rd->n, 1, 0.03,
                                    "trajectory SF");
            }
        }
    }
}

/* The rudder of a real turning run: glidesim's own turning_B output when a
 * built executable is at hand ($GLIDESIM), else skipped. Its +20/-50 deg
 * steps must lie strictly inside the frame. */
static void test_real_turning_rudder(void **state)
{
    fx *f = *state;
    const char *exe = getenv("GLIDESIM");
    if (!exe || !*exe) {
        skip();
        return;
    }
    char cmd[2048], dir[700];
    snprintf(dir, sizeof dir, "%s/turning_B", f->tmp);
    snprintf(cmd, sizeof cmd, "'%s' run scenes/paper/turning_B.yaml -o '%s' >/dev/null 2>&1", exe, dir);
    if (system(cmd) != 0) {
        skip();
        return;
    }
    gs_run_data run;
    gs_error err = {0};
    assert_int_equal(gs_run_data_load(&run, dir, &err), 0);
    /* piecewise constant: two levels only, 20 then -50 */
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < run.n; i++) {
        lo = fmin(lo, run.col[GS_COL_RUDDER][i]);
        hi = fmax(hi, run.col[GS_COL_RUDDER][i]);
    }
    assert_float_equal(lo, -50, 1e-9);
    assert_float_equal(hi, 20, 1e-9);
    const gs_run_data *runs[1] = {&run};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_RUDDER, .runs = runs, .n_runs = 1};
    draw_info(&d, &in);
    assert_inside_frame(&in, run.col[GS_COL_T], run.col[GS_COL_RUDDER], run.n, 0, 0.03, "turning_B rudder");
    d.figure = GS_FIG_YAW_RATE;
    draw_info(&d, &in);
    assert_inside_frame(&in, run.col[GS_COL_T], run.col[GS_COL_SG_R], run.n, 0, 0.03, "turning_B SG yaw rate");
    assert_inside_frame(&in, run.col[GS_COL_T], run.col[GS_COL_SF_R], run.n, 0, 0.03, "turning_B SF yaw rate");
    gs_run_data_free(&run);
}

/* ---- instant labels of the vertical plane --------------------------------- */

static int boxes_intersect(const gs_plot_text *a, const gs_plot_text *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* Looping runs come back to the same xi: fixture B (a 12 m circle every
 * 60 s) is at the same north at t = 0 and 150 s and at t = 50 and 100 s;
 * a 50 s circle is at the same north at all five instants. The five
 * "t = ..." labels (or their numbers, keyed in the legend) must all be
 * drawn, none overlapping another, none over an SF marker, all inside the
 * plot area and each near its own marker. Returns 1 if numbers were used. */
static int check_instant_labels(const gs_run_data *run, const char *what)
{
    const gs_run_data *runs[1] = {run};
    gs_plot_info in;
    gs_plot_desc d = {.figure = GS_FIG_VERTICAL, .runs = runs, .n_runs = 1};
    draw_info(&d, &in);
    const gs_plot_text *notes[8];
    int n = 0;
    for (int i = 0; i < in.n_texts && n < 8; i++)
        if (!strcmp(in.texts[i].role, "note")) notes[n++] = &in.texts[i];
    assert_int_equal(n, 5);
    double f = 9.0, t0 = run->col[GS_COL_T][0], t1 = run->col[GS_COL_T][run->n - 1];
    for (int i = 0; i < n; i++) {
        const gs_plot_text *a = notes[i];
        for (int j = i + 1; j < n; j++)
            if (boxes_intersect(a, notes[j]))
                fail_msg("%s: labels '%s' and '%s' overlap", what, a->text, notes[j]->text);
        if (a->x < in.area_x || a->y < in.area_y || a->x + a->w > in.area_x + in.area_w ||
            a->y + a->h > in.area_y + in.area_h)
            fail_msg("%s: label '%s' leaves the plot area", what, a->text);
        /* the i-th instant is at t0 + i (t1 - t0) / 4, a sample of the 0.1 s grid */
        size_t k = (size_t)lround((t1 - t0) * i / 4.0 / 0.1);
        double mx = frame_px(&in, run->col[GS_COL_SF_NORTH][k]), my = frame_py(&in, run->col[GS_COL_SF_DOWN][k]);
        char want[32], num[16];
        snprintf(want, sizeof want, "t = %.0f s", run->col[GS_COL_T][k]);
        snprintf(num, sizeof num, "%d", i + 1);
        /* a label, or (points too crowded) its number with the time in the legend key */
        if (strcmp(a->text, want) != 0) {
            assert_string_equal(a->text, num);
            if (!has_text(&in, "key", num) || !has_text(&in, "legend", want))
                fail_msg("%s: note %s has no key entry '%s'", what, num, want);
        }
        double dx = mx < a->x ? a->x - mx : mx > a->x + a->w ? mx - a->x - a->w : 0;
        double dy = my < a->y ? a->y - my : my > a->y + a->h ? my - a->y - a->h : 0;
        if (hypot(dx, dy) > 6 * f) fail_msg("%s: label '%s' is %.0f pt from its marker", what, a->text, hypot(dx, dy));
        for (int m = 0; m < 5; m++) {
            size_t km = (size_t)lround((t1 - t0) * m / 4.0 / 0.1);
            double qx = frame_px(&in, run->col[GS_COL_SF_NORTH][km]), qy = frame_py(&in, run->col[GS_COL_SF_DOWN][km]);
            if (qx > a->x && qx < a->x + a->w && qy > a->y && qy < a->y + a->h)
                fail_msg("%s: label '%s' covers the marker of instant %d", what, a->text, m);
        }
    }
    return !strcmp(notes[0]->text, "1");
}

static void test_vertical_labels_apart(void **state)
{
    fx *f = *state;
    /* two pairs of coinciding points: room for labels beside them */
    assert_int_equal(check_instant_labels(&f->b, "12 m circle, 60 s"), 0);
    char dir[700];
    snprintf(dir, sizeof dir, "%s/L", f->tmp);
    fixture_desc dl = {.radius_m = 12, .period_s = 50, .duration_s = 200};
    assert_true(fixture_write(dir, &dl) > 0);
    gs_run_data l;
    gs_error err = {0};
    assert_int_equal(gs_run_data_load(&l, dir, &err), 0);
    /* the premise: all five instants within a few cm of one xi */
    for (int k = 1; k < 5; k++) assert_float_equal(l.col[GS_COL_SF_NORTH][k * 500], l.col[GS_COL_SF_NORTH][0], 1e-6);
    /* five markers within 0.22 m of depth, about one marker height at this
     * scale: whichever spot a label takes, another point is nearer to it
     * than its own, so the labels become numbers with a key */
    assert_int_equal(check_instant_labels(&l, "12 m circle, 50 s"), 1);
    gs_run_data_free(&l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_run_overlay_svg),      cmocka_unit_test(test_trajectory_axes),
        cmocka_unit_test(test_legend_outside_when_full), cmocka_unit_test(test_heading_unwrapped),
        cmocka_unit_test(test_heading_error_mae),        cmocka_unit_test(test_time_window),
        cmocka_unit_test(test_same_input_same_svg),      cmocka_unit_test(test_file_sizes),
        cmocka_unit_test(test_eight_runs_vertical),      cmocka_unit_test(test_every_figure),
        cmocka_unit_test(test_until_keeps_axes),         cmocka_unit_test(test_data_inside_frame),
        cmocka_unit_test(test_real_turning_rudder),      cmocka_unit_test(test_vertical_labels_apart),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
