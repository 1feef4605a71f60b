/* test_plot_read: the strict readers behind `glidesim plot`: timeseries.csv
 * by column name, and summary.json. Good input must come back exactly (the
 * fixture's closed-form values), bad input must fail naming file, line and
 * column. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "json_read.h"
#include "run_data.h"
#include "test_plot_fixture.h"

#define PI 3.14159265358979323846

static void test_fixture_roundtrip(void **state)
{
    (void)state;
    char *tmp = fixture_tmpdir();
    char dir[600];
    snprintf(dir, sizeof dir, "%s/circle_A", tmp);
    fixture_desc fd = {.radius_m = 20, .period_s = 100, .duration_s = 50, .extra_column = 1};
    size_t rows = fixture_write(dir, &fd);
    assert_int_equal(rows, 501);
    gs_run_data r;
    gs_error err = {0};
    assert_int_equal(gs_run_data_load(&r, dir, &err), 0);
    assert_int_equal(r.n, 501);
    assert_string_equal(r.name, "circle_A");
    /* row 250: t = 25 s, a quarter turn: SG at (north 20, east 20) */
    assert_float_equal(r.col[GS_COL_T][250], 25.0, 1e-9);
    assert_float_equal(r.col[GS_COL_SG_NORTH][250], 20.0, 1e-6);
    assert_float_equal(r.col[GS_COL_SG_EAST][250], 20.0, 1e-6);
    assert_float_equal(r.col[GS_COL_SG_HEADING][250], 90.0, 1e-6);
    assert_true(r.has_col[GS_COL_HEADING_TARGET]);
    assert_false(r.has_heading_target); /* all "nan" */
    assert_true(isnan(r.sg_mae_deg));   /* "heading": null */
    assert_float_equal(gs_json_get_number(&r.summary, "hs_realised_m", 0), 0.49, 1e-12);
    gs_run_data_free(&r);
    fixture_rm_rf(tmp);
    free(tmp);
}

static int parse_csv(const char *text, gs_error *err)
{
    gs_run_data r;
    memset(&r, 0, sizeof r);
    int rc = gs_run_data_parse_csv(&r, text, strlen(text), "x/timeseries.csv", err);
    gs_run_data_free(&r);
    return rc;
}

static const char *HDR = "t_s,sf_north_m,sf_east_m,sf_down_m,sf_heading_deg,sf_u_m_s,sf_v_m_s,sf_w_m_s,sf_r_deg_s,"
                         "sg_north_m,sg_east_m,sg_down_m,sg_heading_deg,sg_u_m_s,sg_v_m_s,sg_w_m_s,sg_r_deg_s,"
                         "rudder_deg,foil_pitch_deg,tension_n,wave_elevation_sf_m";
static const char *ROW0 = "0,0,0,0,0,0,0,0,0,0,0,6,0,0,0,0,0,0,0,100,0";
static const char *ROW1 = "0.1,0,0,0,0,0,0,0,0,0,0,6,0,0,0,0,0,0,0,100,0";

static void test_csv_minimal_header(void **state)
{
    (void)state;
    char text[2048];
    gs_error err = {0};
    /* only the 21 base columns, CRLF line ends: fine; the optional ones are NaN */
    snprintf(text, sizeof text, "%s\r\n%s\r\n%s\r\n", HDR, ROW0, ROW1);
    gs_run_data r;
    memset(&r, 0, sizeof r);
    assert_int_equal(gs_run_data_parse_csv(&r, text, strlen(text), "x", &err), 0);
    assert_int_equal(r.n, 2);
    assert_false(r.has_col[GS_COL_HEADING_TARGET]);
    assert_true(isnan(r.col[GS_COL_HEADING_TARGET][1]));
    assert_float_equal(r.col[GS_COL_SG_DOWN][1], 6.0, 0);
    gs_run_data_free(&r);
}

static void test_csv_errors(void **state)
{
    (void)state;
    char text[4096];
    gs_error err;

    memset(&err, 0, sizeof err);
    assert_int_equal(parse_csv("", &err), -1);
    assert_string_equal(err.file, "x/timeseries.csv");

    /* a required column missing: the key names it */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n", strstr(HDR, "sf_north_m"));
    assert_int_equal(parse_csv(text, &err), -1);
    assert_int_equal(err.line, 1);
    assert_string_equal(err.key, "t_s");

    /* a short row on line 3 */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n%s\n0.1,0,0\n", HDR, ROW0);
    assert_int_equal(parse_csv(text, &err), -1);
    assert_int_equal(err.line, 3);
    assert_non_null(strstr(err.message, "fields"));

    /* a word where a number belongs: line and column */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n%s\n0.1,0,0,0,0,0,0,0,0,0,0,abc,0,0,0,0,0,0,0,100,0\n", HDR, ROW0);
    assert_int_equal(parse_csv(text, &err), -1);
    assert_int_equal(err.line, 3);
    assert_string_equal(err.key, "sg_down_m");

    /* nan is only allowed for the heading target */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n%s\nnan,0,0,0,0,0,0,0,0,0,0,6,0,0,0,0,0,0,0,100,0\n", HDR, ROW0);
    assert_int_equal(parse_csv(text, &err), -1);
    assert_string_equal(err.key, "t_s");

    /* time must increase */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n%s\n%s\n%s\n", HDR, ROW0, ROW1, ROW1);
    assert_int_equal(parse_csv(text, &err), -1);
    assert_int_equal(err.line, 4);

    /* header only */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n", HDR);
    assert_int_equal(parse_csv(text, &err), -1);

    /* a blank line in the middle */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s\n%s\n\n%s\n", HDR, ROW0, ROW1);
    assert_int_equal(parse_csv(text, &err), -1);
    assert_int_equal(err.line, 3);

    /* a column twice */
    memset(&err, 0, sizeof err);
    snprintf(text, sizeof text, "%s,t_s\n", HDR);
    assert_int_equal(parse_csv(text, &err), -1);
    assert_string_equal(err.key, "t_s");
}

static void test_missing_files(void **state)
{
    (void)state;
    char *tmp = fixture_tmpdir();
    gs_run_data r;
    gs_error err = {0};
    char dir[600], path[700];
    snprintf(dir, sizeof dir, "%s/nothing_here", tmp);
    assert_int_equal(gs_run_data_load(&r, dir, &err), -1);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    assert_string_equal(err.file, path);

    /* CSV fine, summary.json broken: the error names summary.json and its line */
    fixture_desc fd = {0};
    snprintf(dir, sizeof dir, "%s/broken_summary", tmp);
    fixture_write(dir, &fd);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    FILE *f = fopen(path, "w");
    fputs("{\n  \"seed\": 1,\n  \"phases\": [1, 2,]\n}\n", f);
    fclose(f);
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_run_data_load(&r, dir, &err), -1);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, 3);

    /* summary.json counts more rows than the CSV has: truncated, refused */
    f = fopen(path, "w");
    fputs("{\"seed\": 1, \"samples\": 999999}\n", f);
    fclose(f);
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_run_data_load(&r, dir, &err), -1);
    assert_string_equal(err.key, "samples");
    assert_non_null(strstr(err.message, "truncated"));
    fixture_rm_rf(tmp);
    free(tmp);
}

static void test_json_values(void **state)
{
    (void)state;
    const char *t = "{\"a\": [1, -2.5e3, 0.125, true, false, null],\n"
                    " \"s\": \"caf\\u00e9 \\ud83c\\udf0a \\\"q\\\" \\\\ \\n\",\n"
                    " \"o\": {\"k\": {}}, \"e\": []}";
    gs_json v;
    gs_error err = {0};
    assert_int_equal(gs_json_parse(t, strlen(t), "t.json", &v, &err), 0);
    const gs_json *a = gs_json_get(&v, "a");
    assert_non_null(a);
    assert_int_equal(a->type, GS_JSON_ARRAY);
    assert_int_equal(a->n, 6);
    assert_float_equal(a->items[1].number, -2500.0, 0);
    assert_float_equal(a->items[2].number, 0.125, 0);
    assert_int_equal(a->items[3].type, GS_JSON_TRUE);
    assert_int_equal(a->items[4].type, GS_JSON_FALSE);
    assert_int_equal(a->items[5].type, GS_JSON_NULL);
    /* e-acute is C3 A9, U+1F30A (a surrogate pair) is F0 9F 8C 8A */
    assert_string_equal(gs_json_get(&v, "s")->string, "caf\xc3\xa9 \xf0\x9f\x8c\x8a \"q\" \\ \n");
    assert_int_equal(gs_json_get(gs_json_get(&v, "o"), "k")->type, GS_JSON_OBJECT);
    assert_int_equal(gs_json_get(&v, "e")->n, 0);
    assert_null(gs_json_get(&v, "missing"));
    gs_json_free(&v);
}

static void test_json_errors(void **state)
{
    (void)state;
    const struct {
        const char *text;
        int line;
    } BAD[] = {
        {"{\"a\": 1,}", 1},  {"{\"a\": 1\n\"b\": 2}", 2},
        {"[1, 2", 1},        {"{\"a\": nan}", 1},
        {"{\"a\": 01}", 1},  {"{\"a\": \"unterminated}", 1},
        {"{\"a\": 1} x", 1}, {"\n\n{\"a\": tru}", 3},
        {"\"\\ud800\"", 1},  {"", 1},
    };
    for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; i++) {
        gs_json v;
        gs_error err = {0};
        if (gs_json_parse(BAD[i].text, strlen(BAD[i].text), "b.json", &v, &err) != -1)
            fail_msg("accepted bad JSON #%zu: %s", i, BAD[i].text);
        assert_int_equal(err.kind, GS_ERR_INPUT);
        assert_string_equal(err.file, "b.json");
        if (err.line != BAD[i].line) fail_msg("#%zu: line %d, expected %d", i, err.line, BAD[i].line);
    }
    /* deep nesting is refused, not a stack overflow */
    char deep[400];
    memset(deep, '[', sizeof deep - 1);
    deep[sizeof deep - 1] = '\0';
    gs_json v;
    gs_error err = {0};
    assert_int_equal(gs_json_parse(deep, strlen(deep), "d.json", &v, &err), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fixture_roundtrip), cmocka_unit_test(test_csv_minimal_header),
        cmocka_unit_test(test_csv_errors),        cmocka_unit_test(test_missing_files),
        cmocka_unit_test(test_json_values),       cmocka_unit_test(test_json_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
