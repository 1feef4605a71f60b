/* test_imgcheck_cli: `glidesim hash` and `glidesim compare` as a user runs
 * them: output that parses, exit status 0/1/2, a diff file only when asked
 * and never on bad input. The command functions are called in-process with
 * stdout and stderr captured to files. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "commands.h"
#include "compare.h"
#include "test_imgcheck_synth.h"

#define TMP GS_TEST_BINARY_DIR "/imgcheck-tmp/cli-"

static char out_text[65536], err_text[65536];

static void slurp(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    size_t n = f ? fread(buf, 1, cap - 1, f) : 0;
    buf[n] = '\0';
    if (f) fclose(f);
}

/* Runs a command with argv (NULL-terminated), stdout/stderr into out_text/err_text. */
static int run(int (*cmd)(int, char **), const char **args)
{
    char *argv[32];
    int argc = 0;
    while (args[argc]) {
        argv[argc] = (char *)args[argc];
        argc++;
    }
    argv[argc] = NULL;
    fflush(stdout);
    fflush(stderr);
    int so = dup(1), se = dup(2);
    int fo = open(TMP "stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int fe = open(TMP "stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    assert_true(so >= 0 && se >= 0 && fo >= 0 && fe >= 0);
    dup2(fo, 1);
    dup2(fe, 2);
    int rc = cmd(argc, argv);
    fflush(stdout);
    fflush(stderr);
    dup2(so, 1);
    dup2(se, 2);
    close(so), close(se), close(fo), close(fe);
    slurp(TMP "stdout.txt", out_text, sizeof out_text);
    slurp(TMP "stderr.txt", err_text, sizeof err_text);
    return rc;
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static void save_synth(const char *path, synth_desc d, const gs_png_write_desc *enc)
{
    gs_image img;
    assert_true(synth_make(&img, &d));
    assert_int_equal(gs_image_save_png(&img, path, enc, NULL), 0);
    gs_image_free(&img);
}

static int setup(void **state)
{
    (void)state;
    mkdir(GS_TEST_BINARY_DIR "/imgcheck-tmp", 0777);
    save_synth(TMP "a.png", (synth_desc){0}, &(gs_png_write_desc){.zlib_level = 1});
    save_synth(TMP "a9.png", (synth_desc){0}, &(gs_png_write_desc){.zlib_level = 9, .drop_alpha = true});
    save_synth(TMP "tall.png", (synth_desc){.height = 200}, NULL);
    save_synth(TMP "blue3.png", (synth_desc){.water_db = 3}, NULL);
    gs_image img;
    assert_true(synth_make(&img, &(synth_desc){0}));
    synth_line(&img, 0, 120, 319, 120, 20, 20, 20);
    assert_int_equal(gs_image_save_png(&img, TMP "line.png", NULL, NULL), 0);
    gs_image_free(&img);
    FILE *f = fopen(TMP "text.png", "w");
    assert_non_null(f);
    fputs("not an image\n", f);
    fclose(f);
    return 0;
}

/* One line per image, "xxh3-128:<32 hex> phash:<16 hex> <path>"; two
 * encodings of the same pixels print the same hashes, and they are the
 * library's. */
static void hash_prints_parsable_lines(void **state)
{
    (void)state;
    assert_int_equal(run(gs_cmd_hash, (const char *[]){"hash", TMP "a.png", TMP "a9.png", NULL}), 0);
    char e1[64], p1[64], f1[512], e2[64], p2[64], f2[512];
    assert_int_equal(sscanf(out_text, "%63s %63s %511s\n%63s %63s %511s", e1, p1, f1, e2, p2, f2), 6);
    assert_string_equal(f1, TMP "a.png");
    assert_string_equal(f2, TMP "a9.png");
    assert_string_equal(e1, e2);
    assert_string_equal(p1, p2);
    assert_int_equal(strncmp(e1, "xxh3-128:", 9), 0);
    assert_int_equal(strlen(e1), 9 + 32);
    assert_int_equal(strncmp(p1, "phash:", 6), 0);
    assert_int_equal(strlen(p1), 6 + 16);
    gs_image img;
    assert_true(synth_make(&img, &(synth_desc){0}));
    gs_exact_hash h;
    assert_int_equal(gs_exact_hash_parse(e1, &h), 0);
    assert_true(gs_exact_hash_equal(h, gs_image_exact_hash(&img)));
    uint64_t ph;
    assert_int_equal(gs_phash_parse(p1, &ph), 0);
    assert_true(ph == gs_image_phash(&img));
    gs_image_free(&img);

    assert_int_equal(run(gs_cmd_hash, (const char *[]){"hash", "--json", TMP "a.png", NULL}), 0);
    assert_non_null(strstr(out_text, "\"images\": ["));
    char want[128];
    snprintf(want, sizeof want, "\"exact\": \"%s\"", e1 + 9);
    assert_non_null(strstr(out_text, want));
}

/* A bad file among good ones: exit 2, the file named, nothing on stdout. */
static void hash_refuses_bad_input(void **state)
{
    (void)state;
    assert_int_equal(run(gs_cmd_hash, (const char *[]){"hash", TMP "a.png", TMP "missing.png", NULL}), 2);
    assert_string_equal(out_text, "");
    assert_non_null(strstr(err_text, TMP "missing.png"));
    assert_int_equal(run(gs_cmd_hash, (const char *[]){"hash", TMP "text.png", NULL}), 2);
    assert_non_null(strstr(err_text, "not a PNG"));
    assert_int_equal(run(gs_cmd_hash, (const char *[]){"hash", NULL}), 2);
    assert_int_equal(run(gs_cmd_hash, (const char *[]){"hash", "--bogus", TMP "a.png", NULL}), 2);
    assert_non_null(strstr(err_text, "--bogus"));
}

static void compare_passes_reencoded_frame(void **state)
{
    (void)state;
    assert_int_equal(run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "a9.png", NULL}), 0);
    assert_non_null(strstr(out_text, "identical: yes"));
    assert_non_null(strstr(out_text, "diff_pixels: 0 "));
    assert_non_null(strstr(out_text, "result: pass"));
}

/* Exit 1, the count and the place in the output, and a diff picture of the
 * same size that is loadable. */
static void compare_fails_thin_line_and_writes_diff(void **state)
{
    (void)state;
    const char *diff = TMP "line-diff.png";
    remove(diff);
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "line.png", "--diff", diff, NULL}), 1);
    assert_non_null(strstr(out_text, "diff_pixels: 320 "));
    assert_non_null(strstr(out_text, "diff_box: x 0..319, y 120..120"));
    assert_non_null(strstr(out_text, "result: FAIL"));
    gs_image d;
    assert_int_equal(gs_image_load_png(&d, diff, NULL), 0);
    assert_int_equal(d.width, 320);
    assert_int_equal(d.height, 180);
    gs_image_free(&d);
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "line.png", "--max-diff-pixels", "320", NULL}),
        0);
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "line.png", "--max-diff-ratio=0.0056", NULL}),
        0);
    assert_int_equal(run(gs_cmd_compare, (const char *[]){"compare", "--json", TMP "a.png", TMP "line.png", NULL}), 1);
    assert_non_null(strstr(out_text, "\"diff_pixels\": 320,"));
    assert_non_null(strstr(out_text, "\"pass\": false"));
}

/* The 3-level water shift: reported, within the default, caught by --threshold 0. */
static void compare_threshold_zero_counts_any_change(void **state)
{
    (void)state;
    assert_int_equal(run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "blue3.png", NULL}), 0);
    assert_non_null(strstr(out_text, "identical: no"));
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "blue3.png", "--threshold", "0", NULL}), 1);
}

/* Bad input: exit 2, a message naming the problem, no diff file. */
static void compare_refuses_bad_input(void **state)
{
    (void)state;
    const char *diff = TMP "bad-diff.png";
    remove(diff);
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "tall.png", "--diff", diff, NULL}), 2);
    assert_non_null(strstr(err_text, "sizes differ"));
    assert_non_null(strstr(err_text, "320x200"));
    assert_false(exists(diff));
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "a.png", TMP "missing.png", "--diff", diff, NULL}), 2);
    assert_non_null(strstr(err_text, TMP "missing.png"));
    assert_int_equal(
        run(gs_cmd_compare, (const char *[]){"compare", TMP "text.png", TMP "a.png", "--diff", diff, NULL}), 2);
    assert_non_null(strstr(err_text, "not a PNG"));
    assert_false(exists(diff));
    const char *bad[][8] = {
        {"compare", TMP "a.png", NULL},
        {"compare", TMP "a.png", TMP "a.png", TMP "a.png", NULL},
        {"compare", TMP "a.png", TMP "a.png", "--threshold", "abc", NULL},
        {"compare", TMP "a.png", TMP "a.png", "--threshold", "1.5", NULL},
        {"compare", TMP "a.png", TMP "a.png", "--max-diff-pixels", "-1", NULL},
        {"compare", TMP "a.png", TMP "a.png", "--max-phash-distance", "65", NULL},
        {"compare", TMP "a.png", TMP "a.png", "--threshold", NULL},
        {"compare", TMP "a.png", TMP "a.png", "--frobnicate", "1", NULL},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(run(gs_cmd_compare, bad[i]), 2);
        assert_true(err_text[0] != '\0');
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hash_prints_parsable_lines),
        cmocka_unit_test(hash_refuses_bad_input),
        cmocka_unit_test(compare_passes_reencoded_frame),
        cmocka_unit_test(compare_fails_thin_line_and_writes_diff),
        cmocka_unit_test(compare_threshold_zero_counts_any_change),
        cmocka_unit_test(compare_refuses_bad_input),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
