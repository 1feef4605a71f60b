/* test_sweep_file: the sweep file reader and the case expansion. Counts and
 * order of the cases (first axis slowest, seeds fastest), range points as
 * written, zipped lists, seeds that depend on what a case is and not on
 * where it sits in the list, scatter weights normalised, the climate
 * expectation against a hand computation, and every bad file named by
 * file:line:key. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../sweep/sweep.h"
#include "../sweep/sweep_results.h"

static void parse_ok(gs_sweep *sw, const char *text)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    if (gs_sweep_parse(sw, text, strlen(text), "t.yaml", &err)) {
        char buf[1200];
        gs_error_format(&err, buf, (int)sizeof buf);
        fail_msg("parse failed: %s", buf);
    }
}

/* The file fails to parse with exactly this "file:line: key: " prefix. */
static void parse_fails(const char *text, const char *prefix)
{
    gs_sweep sw;
    gs_error err;
    memset(&err, 0, sizeof err);
    int rc = gs_sweep_parse(&sw, text, strlen(text), "t.yaml", &err);
    char buf[1200];
    gs_error_format(&err, buf, (int)sizeof buf);
    if (rc == 0) {
        gs_sweep_free(&sw);
        fail_msg("expected an error starting '%s'", prefix);
    }
    assert_int_equal(err.kind, GS_ERR_INPUT);
    if (strncmp(buf, prefix, strlen(prefix))) fail_msg("got '%s', expected it to start '%s'", buf, prefix);
}

static void test_expansion_order_and_count(void **state)
{
    (void)state;
    gs_sweep sw;
    parse_ok(&sw, "base: b.yaml\n"
                  "seeds: 2\n"
                  "axes:\n"
                  "  - key: control.rudder_deg\n"
                  "    values: [-20, 0, 20]\n"
                  "  - zip:\n"
                  "      sea.hs_m: [0.5, 1.25]\n"
                  "      sea.peak_frequency_rad_s: [1.0, 0.84]\n");
    gs_sweep_cases c;
    gs_error err;
    assert_int_equal(gs_sweep_expand(&sw, &c, &err), 0);
    assert_int_equal(c.n, 3 * 2 * 2);
    assert_int_equal(c.nvaried, 3);
    assert_string_equal(c.varied_keys[0], "control.rudder_deg");
    assert_string_equal(c.varied_keys[2], "sea.peak_frequency_rad_s");
    /* first axis slowest, the zip's keys together, seeds fastest */
    static const char *const RUDDER[] = {"-20", "-20", "-20", "-20", "0", "0", "0", "0", "20", "20", "20", "20"};
    static const char *const HS[] = {"0.5", "0.5", "1.25", "1.25"};
    static const char *const WP[] = {"1.0", "1.0", "0.84", "0.84"};
    for (int i = 0; i < c.n; i++) {
        char id[16];
        snprintf(id, sizeof id, "%04d", i);
        assert_string_equal(c.cases[i].id, id);
        assert_string_equal(c.cases[i].varied_values[0], RUDDER[i]);
        assert_string_equal(c.cases[i].varied_values[1], HS[i % 4]);
        assert_string_equal(c.cases[i].varied_values[2], WP[i % 4]);
        assert_int_equal(c.cases[i].replicate, i % 2);
        /* overrides: the varied keys then the seed */
        assert_int_equal(c.cases[i].nsets, 4);
        char seed[64];
        snprintf(seed, sizeof seed, "sim.seed=%llu", (unsigned long long)c.cases[i].seed);
        assert_string_equal(c.cases[i].sets[3], seed);
    }
    assert_string_equal(c.cases[5].sets[0], "control.rudder_deg=0");
    gs_sweep_cases_free(&c);
    gs_sweep_free(&sw);
}

static void test_range_points_as_written(void **state)
{
    (void)state;
    gs_sweep sw;
    parse_ok(&sw, "base: b.yaml\naxes:\n  - key: sea.direction_deg\n    range: [0, 1, 0.1]\n"
                  "  - key: control.rudder_deg\n    range: [50, -50, -25]\n");
    assert_int_equal(sw.axes[0].npoints, 11); /* both ends */
    assert_string_equal(sw.axes[0].values[3], "0.3");
    assert_string_equal(sw.axes[0].values[10], "1");
    assert_int_equal(sw.axes[1].npoints, 5);
    assert_string_equal(sw.axes[1].values[2], "0");
    assert_string_equal(sw.axes[1].values[4], "-50");
    gs_sweep_free(&sw);
}

/* The seed belongs to the case (its varied values and replicate), so
 * listing the values in another order, or adding an axis value, keeps it. */
static void test_seeds_follow_the_case(void **state)
{
    (void)state;
    gs_sweep a, b, other;
    parse_ok(&a, "base: b.yaml\nseed: 7\nseeds: 3\naxes:\n  - key: control.rudder_deg\n    values: [-20, 20]\n");
    parse_ok(&b, "base: b.yaml\nseed: 7\nseeds: 3\naxes:\n  - key: control.rudder_deg\n    values: [20, 5, -20]\n");
    parse_ok(&other, "base: b.yaml\nseed: 8\nseeds: 3\naxes:\n  - key: control.rudder_deg\n    values: [-20, 20]\n");
    gs_sweep_cases ca, cb, co;
    gs_error err;
    assert_int_equal(gs_sweep_expand(&a, &ca, &err), 0);
    assert_int_equal(gs_sweep_expand(&b, &cb, &err), 0);
    assert_int_equal(gs_sweep_expand(&other, &co, &err), 0);
    /* a: -20 x {0,1,2}, 20 x {0,1,2}; b: 20 first, -20 last */
    for (int r = 0; r < 3; r++) {
        assert_true(ca.cases[r].seed == cb.cases[6 + r].seed);
        assert_true(ca.cases[3 + r].seed == cb.cases[r].seed);
        assert_true(ca.cases[r].seed != co.cases[r].seed); /* the sweep seed matters */
        assert_true(ca.cases[r].seed < (UINT64_C(1) << 53));
    }
    for (int i = 0; i < ca.n; i++)
        for (int j = 0; j < i; j++) assert_true(ca.cases[i].seed != ca.cases[j].seed);
    gs_sweep_cases_free(&ca);
    gs_sweep_cases_free(&cb);
    gs_sweep_cases_free(&co);
    gs_sweep_free(&a);
    gs_sweep_free(&b);
    gs_sweep_free(&other);

    /* a list of seeds is used as given, the same at every point */
    gs_sweep l;
    parse_ok(&l, "base: b.yaml\nseeds: [11, 12]\naxes:\n  - key: control.rudder_deg\n    values: [0, 10]\n");
    gs_sweep_cases cl;
    assert_int_equal(gs_sweep_expand(&l, &cl, &err), 0);
    assert_int_equal(cl.n, 4);
    assert_true(cl.cases[0].seed == 11 && cl.cases[1].seed == 12 && cl.cases[2].seed == 11 && cl.cases[3].seed == 12);
    gs_sweep_cases_free(&cl);
    gs_sweep_free(&l);
}

static void test_cases_csv(void **state)
{
    (void)state;
    gs_sweep sw;
    parse_ok(&sw, "base: b.yaml\nseeds: [3]\naxes:\n  - key: control.schedule\n"
                  "    values: [[[0, 20]], [[0, 20], [100, -50]]]\n");
    gs_sweep_cases c;
    gs_error err;
    assert_int_equal(gs_sweep_expand(&sw, &c, &err), 0);
    char *csv = gs_sweep_cases_csv(&c, NULL);
    assert_string_equal(csv, "case_id,control.schedule,seed\n"
                             "0000,\"[[0, 20]]\",3\n"
                             "0001,\"[[0, 20], [100, -50]]\",3\n");
    assert_string_equal(c.cases[1].sets[0], "control.schedule=[[0, 20], [100, -50]]");
    free(csv);
    gs_sweep_cases_free(&c);
    gs_sweep_free(&sw);
}

static const char SCATTER[] = "base: b.yaml\n"
                              "seeds: 2\n"
                              "scatter:\n"
                              "  speed_threshold_m_s: 0.25\n"
                              "  bins:\n"
                              "    - {hs_m: [0.1, 0.5], period_s: [2, 4], weight: 30}\n"
                              "    - {hs_m: [0.1, 0.5], period_s: [4, 6], weight: 20}\n"
                              "    - {hs_m: [0.5, 1.25], period_s: [4, 6], weight: 49.95, run_at: {period_s: 5.5}}\n"
                              "  months:\n"
                              "    hs_bands_m: [[0.1, 0.5], [0.5, 1.25]]\n"
                              "    january: [1, 0]\n"
                              "    july: [1, 3]\n";

static void test_scatter_bins(void **state)
{
    (void)state;
    gs_sweep sw;
    parse_ok(&sw, SCATTER);
    assert_int_equal(sw.scatter.nbins, 3);
    /* percent, 99.95 in all: normalised to 1 */
    assert_true(fabs(sw.scatter.bins[0].weight - 30 / 99.95) < 1e-15);
    assert_true(fabs(sw.scatter.bins[1].hs_m - 0.3) < 1e-15 && sw.scatter.bins[1].period_s == 5);
    assert_true(sw.scatter.bins[2].hs_m == 0.875 && sw.scatter.bins[2].period_s == 5.5);
    gs_sweep_cases c;
    gs_error err;
    assert_int_equal(gs_sweep_expand(&sw, &c, &err), 0);
    assert_int_equal(c.n, 6);
    assert_true(c.has_weight);
    assert_string_equal(c.varied_keys[0], "sea.hs_m");
    assert_string_equal(c.varied_keys[1], "sea.peak_period_s");
    assert_string_equal(c.cases[5].varied_values[0], "0.875");
    assert_string_equal(c.cases[5].varied_values[1], "5.5");
    assert_int_equal(c.cases[5].bin, 2);

    /* the climate expectation against the hand computation */
    gs_sweep_outcomes o;
    memset(&o, 0, sizeof o);
    o.n = c.n;
    o.o = calloc((size_t)c.n, sizeof *o.o);
    o.has_column = calloc((size_t)GS_SWEEP_NCOLUMNS, sizeof *o.has_column);
    static const double SPEED[] = {0.10, 0.20, 0.30, 0.40, 0.50, 0.70};
    for (int i = 0; i < c.n; i++) {
        o.o[i].state = GS_CASE_OK;
        o.o[i].values = calloc((size_t)GS_SWEEP_NCOLUMNS, sizeof(double));
        for (int k = 0; k < GS_SWEEP_NCOLUMNS; k++) o.o[i].values[k] = NAN;
        o.o[i].values[1] = SPEED[i]; /* sg_speed_mean_m_s */
        o.o[i].values[5] = 0.1 * i;  /* slack_fraction */
        o.o[i].values[7] = 100;      /* tension_max_n */
        o.o[i].duration_s = 600;
    }
    gs_climate cl;
    assert_int_equal(gs_climate_compute(&sw, &c, &o, &cl), 0);
    double w0 = 30 / 99.95, w1 = 20 / 99.95, w2 = 49.95 / 99.95;
    assert_true(fabs(cl.expected_sg_speed_m_s - (w0 * 0.15 + w1 * 0.35 + w2 * 0.60)) < 1e-12);
    /* below 0.25 m/s: both seeds of bin 0, none of the others */
    assert_true(fabs(cl.probability_below - w0) < 1e-12);
    assert_true(fabs(cl.expected_slack_fraction - (w0 * 0.05 + w1 * 0.25 + w2 * 0.45)) < 1e-12);
    assert_true(fabs(cl.weight_covered - 1) < 1e-12);
    assert_true(isnan(cl.snap_loads_per_day)); /* no snap_count in these summaries */
    /* January: only the low band, split 30:20 between its two bins */
    assert_true(fabs(cl.months[0].expected_sg_speed_m_s - (0.6 * 0.15 + 0.4 * 0.35)) < 1e-12);
    /* July: 1 part low band, 3 parts the one high bin */
    assert_true(fabs(cl.months[6].expected_sg_speed_m_s - (0.25 * (0.6 * 0.15 + 0.4 * 0.35) + 0.75 * 0.60)) < 1e-12);
    /* a failed case leaves its bin to the other seed */
    o.o[5].state = GS_CASE_FAILED;
    gs_climate_free(&cl);
    assert_int_equal(gs_climate_compute(&sw, &c, &o, &cl), 0);
    assert_true(fabs(cl.expected_sg_speed_m_s - (w0 * 0.15 + w1 * 0.35 + w2 * 0.50)) < 1e-12);
    assert_int_equal(cl.cases_failed, 1);
    gs_climate_free(&cl);
    for (int i = 0; i < c.n; i++) free(o.o[i].values);
    free(o.o);
    free(o.has_column);
    gs_sweep_cases_free(&c);
    gs_sweep_free(&sw);
}

static void test_bad_files(void **state)
{
    (void)state;
    parse_fails("axes: []\n", "t.yaml:1: base: missing");
    parse_fails("base: b.yaml\nsede: 3\n", "t.yaml:2: sede: unknown key");
    parse_fails("base: b.yaml\naxes:\n  - key: sea.hs_m\n    values: []\n", "t.yaml:4: sea.hs_m: an empty axis");
    parse_fails("base: b.yaml\naxes:\n  - key: sea.hs_m\n    valuez: [1]\n", "t.yaml:4: axes.valuez: unknown key");
    parse_fails("base: b.yaml\naxes:\n  - key: sea.hs_m\n    values: [1, 2, 1]\n",
                "t.yaml:4: sea.hs_m: this value is listed twice");
    parse_fails("base: b.yaml\naxes:\n  - key: sea.hs_m\n    range: [0, 1, 0]\n", "t.yaml:4: sea.hs_m: range:");
    parse_fails("base: b.yaml\naxes:\n  - zip:\n      sea.hs_m: [1, 2]\n      sea.gamma: [1]\n",
                "t.yaml:5: sea.gamma: zipped lists must have the same length");
    parse_fails("base: b.yaml\naxes:\n  - key: sea.hs_m\n    values: [1]\n  - key: sea.hs_m\n    values: [2]\n",
                "t.yaml:5: sea.hs_m: this key is varied twice");
    parse_fails("base: b.yaml\nseeds: 0\n", "t.yaml:2: seeds:");
    parse_fails("base: b.yaml\nseeds: [1, 2, 1]\n", "t.yaml:2: seeds: this seed is listed twice");
    parse_fails("base: b.yaml\nscatter:\n  bins:\n    - {hs_m: [0, 1], period_s: [2, 4], weight: 0.5}\n",
                "t.yaml:3: scatter.bins: the weights sum to 0.5");
    parse_fails("base: b.yaml\nscatter:\n  bins:\n"
                "    - {hs_m: [0, 1], period_s: [2, 4], weight: 50}\n"
                "    - {hs_m: [0, 1], period_s: [2, 4], weight: 50}\n",
                "t.yaml:5: scatter.bins: this bin overlaps (or repeats) the bin at line 4");
    parse_fails("base: b.yaml\nscatter:\n  bins: []\n", "t.yaml:3: scatter.bins: no bins");
    parse_fails("base: b.yaml\nscatter:\n  bins:\n    - {hs_m: [1, 0.5], period_s: [2, 4], weight: 1}\n",
                "t.yaml:4: scatter.bins.hs_m: the low edge");
    parse_fails("base: b.yaml\nscatter:\n  binz: []\n", "t.yaml:3: scatter.binz: unknown key");
    parse_fails("base: b.yaml\nscatter:\n  bins:\n    - {hs_m: [0, 1], period_s: [2, 4], weight: 1}\n"
                "  months:\n    hs_bands_m: [[0, 1]]\n    jully: [1]\n",
                "t.yaml:7: scatter.months.jully: unknown key");
    parse_fails("base: b.yaml\nscatter:\n  bins:\n    - {hs_m: [0, 1], period_s: [2, 4], weight: 1}\n"
                "axes:\n  - key: sea.hs_m\n    values: [1]\n",
                "t.yaml:6: sea.hs_m: this key is set by the scatter diagram");
    parse_fails("base: b.yaml\nset:\n  sim.seed: 4\n", "t.yaml:3: set.sim.seed:");
    parse_fails("base: [b.yaml\n", "t.yaml:2");
}

/* Keys the scene does not know, and values out of its ranges, are found by
 * loading each case's scene, and reported at the sweep file's line. */
static void test_check_against_the_scene(void **state)
{
    (void)state;
    static const char *const FILES[][2] = {
        {"base: ../scenes/sweeps/base_B_straight.yaml\naxes:\n  - key: sea.hs_mm\n    values: [1]\n",
         "tests/sweep_check.yaml:4: sea.hs_mm: unknown key"},
        {"base: ../scenes/sweeps/base_B_straight.yaml\naxes:\n  - key: sea.hs_m\n    values: [1, 25]\n",
         "tests/sweep_check.yaml:4: sea.hs_m:"},
        {"base: ../scenes/sweeps/base_B_straight.yaml\nset:\n  sea.gamma: 0.5\n",
         "tests/sweep_check.yaml:3: sea.gamma:"},
        {"base: no_such_scene.yaml\n", "tests/no_such_scene.yaml"},
    };
    for (size_t i = 0; i < sizeof FILES / sizeof FILES[0]; i++) {
        gs_sweep sw;
        gs_error err;
        memset(&err, 0, sizeof err);
        assert_int_equal(gs_sweep_parse(&sw, FILES[i][0], strlen(FILES[i][0]), "tests/sweep_check.yaml", &err), 0);
        gs_sweep_cases c;
        assert_int_equal(gs_sweep_expand(&sw, &c, &err), 0);
        assert_int_equal(gs_sweep_check(&sw, &c, &err), -1);
        char buf[1200];
        gs_error_format(&err, buf, (int)sizeof buf);
        if (strncmp(buf, FILES[i][1], strlen(FILES[i][1]))) fail_msg("got '%s', expected '%s...'", buf, FILES[i][1]);
        assert_int_equal(err.kind, GS_ERR_INPUT);
        gs_sweep_cases_free(&c);
        gs_sweep_free(&sw);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_expansion_order_and_count),
        cmocka_unit_test(test_range_points_as_written),
        cmocka_unit_test(test_seeds_follow_the_case),
        cmocka_unit_test(test_cases_csv),
        cmocka_unit_test(test_scatter_bins),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_check_against_the_scene),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
