/* test_render_video_keys: the report-video settings. render.time_scale
 * gives span x fps / time_scale frames, each time_scale / fps simulated
 * seconds after the last (slow motion and time-lapse); the title card
 * darkens the middle band of the frame and writes its text there, leaving
 * the rest as it was; bad values of the new keys exit 2 naming
 * file:line:key, before anything is written. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../render/render_run.h"
#include "../render/title_card.h"
#include "cli_test_util.h"

typedef struct times {
    int n;
    double t[64];
} times;

static void record_time(void *user, uint8_t *rgba, int w, int h, const gs_sample *s)
{
    (void)rgba, (void)w, (void)h;
    times *ts = user;
    if (ts->n < 64) ts->t[ts->n] = s->t_s;
    ts->n++;
}

static void run_scaled(double time_scale, times *ts)
{
    gs_sim_desc sim;
    memset(&sim, 0, sizeof sim);
    sim.duration_s = 1.0;
    sim.sea.hs_m = 0.5;
    gs_render_settings rs;
    memset(&rs, 0, sizeof rs);
    rs.width = 64, rs.height = 36, rs.fps = 10, rs.time_scale = time_scale;
    snprintf(rs.title, sizeof rs.title, "none");
    memset(ts, 0, sizeof *ts);
    gs_render_run_desc d = {.sim = &sim, .settings = &rs, .overlay = record_time, .overlay_user = ts};
    gs_record rec;
    gs_record_init(&rec);
    gs_render_run_result res;
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_render_run(&d, &rec, &res, &err), 0);
    assert_int_equal(res.frames, ts->n);
    assert_int_equal(gs_render_frame_count(&rs, &sim, NULL), ts->n);
    gs_record_free(&rec);
}

static void test_time_scale(void **state)
{
    (void)state;
    times ts;
    run_scaled(2.0, &ts); /* time-lapse: 1 s of simulation in 0.5 s of video */
    assert_int_equal(ts.n, 5);
    for (int k = 0; k < ts.n; k++) assert_true(ts.t[k] > 0.2 * k - 1e-9 && ts.t[k] < 0.2 * k + 1e-9);
    run_scaled(0.5, &ts); /* slow motion: 1 s in 2 s of video */
    assert_int_equal(ts.n, 20);
    for (int k = 0; k < ts.n; k++) assert_true(ts.t[k] > 0.05 * k - 1e-9 && ts.t[k] < 0.05 * k + 1e-9);
}

static void test_title_card(void **state)
{
    (void)state;
    enum { W = 320, H = 180 };
    uint8_t *px = malloc((size_t)W * H * 4);
    memset(px, 128, (size_t)W * H * 4);
    gs_title_card *c = gs_title_card_make(W, H, "turning_B", "Sea state: Hs 1.25 m");
    assert_non_null(c);
    gs_title_card_draw(c, px);
    gs_title_card_free(c);
    int white = 0, dark = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = px + ((size_t)y * W + x) * 4;
            if (y < H / 4 || y >= H - H / 4) {
                assert_int_equal(p[0], 128); /* outside the band: untouched */
                continue;
            }
            white += p[0] > 200;
            dark += p[0] < 60;
        }
    assert_true(white > 100); /* the text */
    assert_true(dark > W * H / 4);
    free(px);
}

static void expect_bad(const char *name, const char *line, const char *key)
{
    char dir[512], path[700];
    cli_fresh_dir(name, dir, sizeof dir);
    snprintf(path, sizeof path, "%s/scene.yaml", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "sim:\n  duration_s: 1\nrender:\n  width: 64\n  height: 36\n%s\n", line);
    fclose(f);
    char out[700];
    snprintf(out, sizeof out, "%s/out", dir);
    const char *args[] = {"render", path, "-o", out, "--no-video", NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 2);
    char where[800];
    snprintf(where, sizeof where, "%s:6", path); /* the key is on line 6 */
    if (!strstr(r.err, where) || !strstr(r.err, key)) fprintf(stderr, "stderr: %s\n", r.err);
    assert_non_null(strstr(r.err, where));
    assert_non_null(strstr(r.err, key));
    assert_false(cli_path_exists(out));
    cli_result_free(&r);
}

static void test_bad_values(void **state)
{
    (void)state;
    expect_bad("ts_negative", "  time_scale: -1", "render.time_scale");
    expect_bad("ts_zero", "  time_scale: 0", "render.time_scale");
    expect_bad("ts_text", "  time_scale: fast", "render.time_scale");
    expect_bad("inset_bad", "  inset: corner", "render.inset");
    expect_bad("aa_bad", "  antialias: smaa", "render.antialias");
    expect_bad("title_list", "  title: [a, b]", "render.title");
    expect_bad("detail_bad", "  sea_detail: maybe", "render.sea_detail");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_time_scale),
        cmocka_unit_test(test_title_card),
        cmocka_unit_test(test_bad_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
