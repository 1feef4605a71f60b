/* test_render_folder: `glidesim render` and its run folder, with real
 * processes and real signals (issue 12, classes 3, 4, 6). Output names that
 * would overwrite the run's own files or leave the folder, and an unknown
 * x264 preset, are refused with exit 2 before any work. A shorter re-render
 * leaves only its own frames. While a render runs, a second one into the
 * folder is refused naming the holder; SIGTERM then stops the first: exit
 * 143, the earlier complete run untouched, the frames so far in
 * demo.partial.mp4, decoded back with libavformat. SIGKILL leaves a
 * demo.partial.mp4 that still decodes (fragmented MP4), and the next
 * render clears the staging folder it left. */
#define _POSIX_C_SOURCE 200809L
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "cli_test_util.h"

#define SCENE "scenes/demo.yaml"
#define TINY  "--set", "render.width=64", "--set", "render.height=36"

/* Frames decoded from path; -1 if it does not open as a video. */
static int decoded_frames(const char *path)
{
    AVFormatContext *fc = NULL;
    if (avformat_open_input(&fc, path, NULL, NULL) != 0) return -1;
    int n = -1;
    int si =
        avformat_find_stream_info(fc, NULL) >= 0 ? av_find_best_stream(fc, AVMEDIA_TYPE_VIDEO, -1, -1, NULL, 0) : -1;
    const AVCodec *dec = si >= 0 ? avcodec_find_decoder(fc->streams[si]->codecpar->codec_id) : NULL;
    AVCodecContext *c = dec ? avcodec_alloc_context3(dec) : NULL;
    if (c && avcodec_parameters_to_context(c, fc->streams[si]->codecpar) >= 0 && avcodec_open2(c, dec, NULL) == 0) {
        AVPacket *pkt = av_packet_alloc();
        AVFrame *fr = av_frame_alloc();
        n = 0;
        while (av_read_frame(fc, pkt) >= 0) {
            if (pkt->stream_index == si && avcodec_send_packet(c, pkt) == 0)
                while (avcodec_receive_frame(c, fr) == 0) n++;
            av_packet_unref(pkt);
        }
        avcodec_send_packet(c, NULL);
        while (avcodec_receive_frame(c, fr) == 0) n++;
        av_frame_free(&fr);
        av_packet_free(&pkt);
    }
    avcodec_free_context(&c);
    avformat_close_input(&fc);
    return n;
}

static void expect_refused(const char *name, const char *a1, const char *a2, const char *needle)
{
    char dir[1024];
    cli_fresh_dir(name, dir, sizeof dir);
    const char *args[] = {"render", SCENE, "-o", dir, TINY, "-q", a1, a2, NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 2);
    if (!strstr(r.err, needle)) fail_msg("stderr: %s", r.err);
    cli_result_free(&r);
    assert_int_equal(cli_dir_count(dir), 0);
}

static void test_bad_names_and_preset_refused_first(void **state)
{
    (void)state;
    expect_refused("render_name_csv", "--set", "render.video_file=timeseries.csv", "render.video_file");
    expect_refused("render_name_up", "--set", "render.video_file=../x.mp4", "not a path");
    expect_refused("render_name_json", "--video", "summary.json", "--video");
    expect_refused("render_name_hidden", "--video", ".x.mp4", "--video");
    expect_refused("render_preset", "--set", "render.preset=bogus", "render.preset");
}

static int count_pngs(const char *dir)
{
    char frames[1200];
    snprintf(frames, sizeof frames, "%s/frames", dir);
    return cli_dir_count(frames);
}

static void test_shorter_rerender_leaves_only_its_frames(void **state)
{
    (void)state;
    char dir[1024];
    cli_fresh_dir("render_rerender", dir, sizeof dir);
    const char *longer[] = {"render", SCENE, "-o", dir, TINY, "--set", "sim.duration_s=0.5", "--png", "-q", NULL};
    cli_result r = cli_run(NULL, longer);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    assert_int_equal(count_pngs(dir), 15);
    const char *shorter[] = {"render", SCENE, "-o", dir, TINY, "--set", "sim.duration_s=0.2", "--png", "-q", NULL};
    r = cli_run(NULL, shorter);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    assert_int_equal(count_pngs(dir), 6);
    char path[1200];
    snprintf(path, sizeof path, "%s/demo.mp4", dir);
    assert_int_equal(decoded_frames(path), 6);
    snprintf(path, sizeof path, "%s/demo.partial.mp4", dir);
    assert_false(cli_path_exists(path));
}

static int has_fragment(const char *path)
{
    size_t n = 0;
    char *s = cli_read_file(path, &n);
    int found = 0;
    for (size_t i = 0; s && i + 4 <= n && !found; i++) found = !memcmp(s + i, "moof", 4);
    free(s);
    return found;
}

/* A long render into a folder holding a finished run, stopped by sig once
 * the partial video has its first fragment. */
static void interrupt_render(const char *name, int sig, int expect_status)
{
    char dir[1024], log[1100], partial[1200], lock[1100];
    cli_fresh_dir(name, dir, sizeof dir);
    snprintf(log, sizeof log, "%s.err", dir);
    snprintf(partial, sizeof partial, "%s/demo.partial.mp4", dir);
    snprintf(lock, sizeof lock, "%s/.glidesim.lock", dir);
    const char *first[] = {"run", SCENE, "--set", "sim.duration_s=3", "-o", dir, "-q", NULL};
    cli_result r = cli_run(NULL, first);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    char csv0[1200];
    snprintf(csv0, sizeof csv0, "%s/timeseries.csv", dir);
    char *before = cli_read_file(csv0, NULL);
    assert_non_null(before);
    int files0 = cli_dir_count(dir); /* what a run leaves */

    const char *args[] = {"render", SCENE, "-o", dir, TINY, "--set", "sim.duration_s=120", "--png", "-q", NULL};
    pid_t pid = cli_spawn(args, log);
    char holder[64];
    snprintf(holder, sizeof holder, "pid %ld", (long)pid);
    assert_int_equal(cli_wait_for_file(lock, holder, 60.0), 0);
    if (sig == SIGTERM) { /* meanwhile a second render is refused, naming this one */
        const char *second[] = {"render", SCENE, "-o", dir, TINY, "--set", "sim.duration_s=0.2", "-q", NULL};
        r = cli_run(NULL, second);
        cli_expect_status(&r, 2);
        if (!strstr(r.err, holder) || !strstr(r.err, "glidesim render")) fail_msg("stderr: %s", r.err);
        cli_result_free(&r);
    }
    for (double t = 0; t < 90 && !has_fragment(partial); t += 0.05) cli_sleep(0.05);
    assert_true(has_fragment(partial));
    kill(pid, sig);
    int st = cli_wait(pid);
    char *err = cli_read_file(log, NULL);
    if (st != expect_status) fail_msg("exit status %d, expected %d; stderr:\n%s", st, expect_status, err);
    /* the earlier run untouched; the partial video decodes */
    char *after = cli_read_file(csv0, NULL);
    assert_non_null(after);
    assert_string_equal(before, after);
    char summary[1200];
    snprintf(summary, sizeof summary, "%s/summary.json", dir);
    assert_true(cli_path_exists(summary));
    assert_int_equal(count_pngs(dir), -1); /* the earlier run had no frames, nor does the folder now */
    int frames = decoded_frames(partial);
    if (frames < 1) fail_msg("%s decodes to %d frames", partial, frames);
    if (expect_status < 1000) {
        assert_non_null(strstr(err, "stopped by SIGTERM"));
        assert_non_null(strstr(err, "demo.partial.mp4"));
        assert_int_equal(cli_dir_count(dir), files0 + 1); /* the earlier run and the partial video */
    } else {                                     /* the next writer clears what the kill left beside the folder */
        const char *again[] = {"run", SCENE, "--set", "sim.duration_s=1", "-o", dir, "-q", NULL};
        r = cli_run(NULL, again);
        cli_expect_status(&r, 0);
        cli_result_free(&r);
        assert_int_equal(cli_dir_count(dir), files0);
        char parent[1100], stale[1300];
        snprintf(parent, sizeof parent, "%s", dir);
        *strrchr(parent, '/') = '\0';
        snprintf(stale, sizeof stale, "%s/.%s.glidesim-staging.%ld", parent, strrchr(dir, '/') + 1, (long)pid);
        assert_false(cli_path_exists(stale));
    }
    free(before);
    free(after);
    free(err);
    unlink(log);
}

static void test_sigterm_leaves_playable_partial(void **state)
{
    (void)state;
    interrupt_render("render_sigterm", SIGTERM, 143);
}

static void test_sigkill_leaves_playable_partial(void **state)
{
    (void)state;
    interrupt_render("render_sigkill", SIGKILL, 1000 + SIGKILL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_names_and_preset_refused_first),
        cmocka_unit_test(test_shorter_rerender_leaves_only_its_frames),
        cmocka_unit_test(test_sigterm_leaves_playable_partial),
        cmocka_unit_test(test_sigkill_leaves_playable_partial),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
