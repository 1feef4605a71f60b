/* test_edge_values: user-derived numbers at the edges of their ranges that
 * once reached a float -> int conversion out of range (undefined behaviour,
 * caught by clang's float-cast-overflow): a tiny render.time_scale asked for
 * 3e302 frames; plot's --dpi nan and a sweep figure's unbounded --size and
 * --dpi became pixel counts; a progress estimate of 1e300 s became hours.
 * Each is now refused first, exit 2, naming file, line and key (or the
 * option), or held in range. Also: every render.* error found after loading
 * (output name, codec, preset, frame count) names the line of its key. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../app/progress.h"
#include "../render/render_run.h"
#include "cli_test_util.h"

/* Writes a scene whose line 6 is "  <render_line>" (lines 1-5 fixed). */
static void write_scene(const char *path, const char *duration, const char *render_line)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "sim:\n  duration_s: %s\nrender:\n  width: 64\n  height: 64\n  %s\n", duration, render_line);
    fclose(f);
}

/* glidesim render on a scene with that line 6: exit 2, a message on
 * stderr starting with expect (the file name replaced by "S:"; libx264 may
 * print its own line first), nothing in the folder. */
static void render_refused(const char *name, const char *duration, const char *render_line, const char *const *extra,
                           const char *expect)
{
    char dir[1024], scene[1100], out[1100];
    cli_fresh_dir(name, dir, sizeof dir);
    snprintf(scene, sizeof scene, "%s/s.yaml", dir);
    snprintf(out, sizeof out, "%s/out", dir);
    write_scene(scene, duration, render_line);
    const char *args[12] = {"render", scene, "-o", out, "-q"};
    int n = 5;
    for (int i = 0; extra && extra[i]; i++) args[n++] = extra[i];
    args[n] = NULL;
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 2);
    char want[1800];
    if (!strncmp(expect, "S:", 2))
        snprintf(want, sizeof want, "glidesim: %s:%s", scene, expect + 2);
    else
        snprintf(want, sizeof want, "glidesim: %s", expect);
    if (!strstr(r.err, want)) fail_msg("stderr:\n%s\nexpected a line starting:\n%s", r.err, want);
    assert_int_equal(cli_path_exists(out), 0);
    cli_result_free(&r);
}

static void test_tiny_time_scale_refused_at_its_line(void **state)
{
    (void)state;
    render_refused("edge_ts", "10", "time_scale: 1e-300", NULL,
                   "S:6: render.time_scale: the render would have 3e+302 frames");
    /* a render of 3e7 frames from the duration alone */
    render_refused("edge_dur", "1e6", "camera: side", NULL, "S:2: sim.duration_s: the render would have 3e+07 frames");
    static const char *const fps[] = {"--set", "render.fps=1000", NULL};
    render_refused("edge_fps", "1e5", "camera: side", fps, "--set: render.fps: the render would have 1e+08 frames");
}

/* The count in double, and the integer held at the limit, not cast from
 * 3e302 (UBSan float-cast-overflow in the clang build). */
static void test_frame_count_held_in_range(void **state)
{
    (void)state;
    gs_render_settings rs;
    memset(&rs, 0, sizeof rs);
    rs.time_scale = 1e-300;
    gs_sim_desc sim;
    memset(&sim, 0, sizeof sim);
    sim.duration_s = 10;
    assert_true(gs_render_frame_count_exact(&rs, &sim) > 1e302);
    double t0 = -1;
    assert_int_equal(gs_render_frame_count(&rs, &sim, &t0), GS_RENDER_MAX_FRAMES);
    assert_true(t0 == 0.0);
    rs.time_scale = 2; /* 10 s at 30 fps, twice as fast: 150 frames */
    assert_int_equal(gs_render_frame_count(&rs, &sim, NULL), 150);
}

static void test_render_key_errors_name_their_line(void **state)
{
    (void)state;
    render_refused("edge_vf", "1", "video_file: timeseries.csv", NULL,
                   "S:6: render.video_file: 'timeseries.csv' is one of the run's own files");
    render_refused("edge_vf2", "1", "video_file: ../x.mp4", NULL, "S:6: render.video_file: '../x.mp4'");
    render_refused("edge_codec", "1", "codec: nosuchcodec", NULL, "S:6: render.codec: no video encoder named");
    render_refused("edge_preset", "1", "preset: nosuchpreset", NULL, "S:6: render.preset:");
    /* given with --set, the error says so */
    static const char *const set[] = {"--set", "render.video_file=summary.json", NULL};
    render_refused("edge_vf3", "1", "camera: side", set, "--set: render.video_file: 'summary.json'");
}

static void plot_refused(const char *const *args, const char *expect)
{
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 2);
    if (!strstr(r.err, expect)) fail_msg("stderr:\n%s\nexpected '%s'", r.err, expect);
    cli_result_free(&r);
}

static void test_plot_sizes_refused_first(void **state)
{
    (void)state;
    const char *a1[] = {"plot", "nowhere", "--figure", "track", "--dpi", "nan", "-o", "x.png", NULL};
    plot_refused(a1, "--dpi 'nan': expected a number from 30 to 2400");
    /* a sweep figure's options: the same bounds as a run folder's */
    const char *a2[] = {"plot", "nowhere", "--figure", "speed-map", "--dpi", "1e9", "-o", "x.png", NULL};
    plot_refused(a2, "--dpi expects a number from 30 to 2400, got 1e9");
    const char *a3[] = {"plot", "nowhere", "--figure", "speed-map", "--size", "1e300x100", "-o", "x.png", NULL};
    plot_refused(a3, "--size expects WxH in mm, each 20..2000, got 1e300x100");
    const char *a4[] = {"plot",  "nowhere", "--figure", "speed-map", "--size", "2000x2000",
                        "--dpi", "2400",    "-o",       "x.png",     NULL};
    plot_refused(a4, "use --dpi 208 or less for this size");
}

static void test_progress_of_any_length(void **state)
{
    (void)state;
    char t[32];
    gs_progress_format_duration(7260, t, sizeof t);
    assert_string_equal(t, "2h01m");
    gs_progress_format_duration(3600.0 * 999999, t, sizeof t);
    assert_string_equal(t, "999999h00m");
    gs_progress_format_duration(1e300, t, sizeof t);
    assert_string_equal(t, ">1e6h");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tiny_time_scale_refused_at_its_line),
        cmocka_unit_test(test_frame_count_held_in_range),
        cmocka_unit_test(test_render_key_errors_name_their_line),
        cmocka_unit_test(test_plot_sizes_refused_first),
        cmocka_unit_test(test_progress_of_any_length),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
