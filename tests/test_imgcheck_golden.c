/* test_imgcheck_golden: the golden-frame regression scheme is not blind.
 * Runs `$GLIDESIM golden` on tests/golden: the unchanged scenes pass; every
 * deliberate change (umbilical hidden, float moved 5 cm, water 3 levels
 * bluer, one frame later, another seed) fails, on the exact-hash path and on
 * the tolerant path; frames are identical across OSMesa/EGL and llvmpipe
 * thread counts; a failure leaves the new frame and a diff; baselines change
 * only with --update. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "image.h"

#define OUT GS_TEST_BINARY_DIR "/Testing/Temporary/golden-test"

static const char *const CASES[] = {"follow_calm", "side_moderate", "slack_umbilical", "top_turning",
                                    "underwater",  "lumped_taut",   "lumped_slack"};
#define NCASES 7

static char output[1 << 16];
static int same_identity = -1; /* does this machine render like the baselines? */

/* Runs "env glidesim golden args" with output in `output`; the exit status. */
static int golden(const char *env, const char *args)
{
    const char *exe = getenv("GLIDESIM");
    assert_non_null(exe);
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s '%s' golden %s 2>&1", env ? env : "", exe, args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t n = fread(output, 1, sizeof output - 1, p);
    output[n] = '\0';
    int st = pclose(p);
    assert_true(WIFEXITED(st));
    return WEXITSTATUS(st);
}

/* "golden <case>: pass" or "golden <case>: FAIL" in the last output? */
static int case_failed(const char *name)
{
    char want[128];
    snprintf(want, sizeof want, "golden %s: FAIL\n", name);
    if (strstr(output, want)) return 1;
    snprintf(want, sizeof want, "golden %s: pass\n", name);
    assert_non_null(strstr(output, want));
    return 0;
}

static void unchanged_scenes_pass(void **state)
{
    (void)state;
    int rc = golden(NULL, "--out " OUT "/unchanged");
    if (rc) fprintf(stderr, "%s", output);
    assert_int_equal(rc, 0);
    for (int i = 0; i < NCASES; i++) assert_false(case_failed(CASES[i]));
    same_identity = strstr(output, "tolerant path") == NULL;
    print_message("golden: %s path (renderer identity %s the baselines')\n", same_identity ? "exact-hash" : "tolerant",
                  same_identity ? "matches" : "differs from");
    /* the tolerant path accepts the unchanged frames too */
    assert_int_equal(golden(NULL, "--tolerant --quiet --out " OUT "/unchanged"), 0);
}

/* Each mutation must fail every case where it changes what is drawn. The
 * exceptions are physical, not blind spots of the check: from the top
 * camera the umbilical runs straight down under the float and cannot be
 * seen, so hiding it changes no pixel (the exact path agrees: that case
 * passes there too). A 5 cm move seen from the top camera shifts everything
 * by well under a pixel: the exact path fails it, the tolerant one cannot. */
static void mutations_fail_on_both_paths(void **state)
{
    (void)state;
    static const char *const mutations[] = {"hide-umbilical", "move-float", "water-shift", "frame-later"};
    for (int tolerant = 0; tolerant <= 1; tolerant++)
        for (int m = 0; m < 4; m++) {
            char args[512];
            snprintf(args, sizeof args, "--quiet --mutate %s %s --out %s/mutant-%s%s", mutations[m],
                     tolerant ? "--tolerant" : "", OUT, mutations[m], tolerant ? "-tolerant" : "");
            assert_int_equal(golden(NULL, args), 1);
            /* on another identity the "exact" round takes the tolerant path too */
            int tolerant_path = tolerant || same_identity != 1;
            for (int i = 0; i < NCASES; i++) {
                int top = !strcmp(CASES[i], "top_turning");
                if (top && m == 0) {
                    assert_false(case_failed(CASES[i]));
                    continue;
                }
                if (top && m == 1 && tolerant_path) continue;
                if (!case_failed(CASES[i]))
                    fail_msg("mutation %s%s was not caught in case %s:\n%s", mutations[m],
                             tolerant ? " (tolerant path)" : "", CASES[i], output);
            }
        }
}

/* One frame later is exactly the baseline's next frame (the frames are 1/fps
 * apart): same pixels from another run, another renderer instance. */
static void one_frame_later_is_the_next_frame(void **state)
{
    (void)state;
    if (same_identity != 1) skip();
    assert_int_equal(golden(NULL, "--mutate frame-later --out " OUT "/later side_moderate"), 1);
    const char *line = strstr(output, "frame 0 (t = 8 s): FAIL: exact hash ");
    assert_non_null(line);
    char got[33];
    assert_int_equal(sscanf(line, "frame 0 (t = 8 s): FAIL: exact hash %32s", got), 1);
    FILE *f = fopen("tests/golden/side_moderate/baseline.json", "r");
    assert_non_null(f);
    static char json[8192];
    json[fread(json, 1, sizeof json - 1, f)] = '\0';
    fclose(f);
    const char *frame1 = strstr(json, "\"frame-01.png\"");
    assert_non_null(frame1);
    char want[64];
    snprintf(want, sizeof want, "\"exact\": \"%s\"", got);
    assert_non_null(strstr(frame1, want));
}

/* Same scene and seed: the same bytes through EGL and OSMesa and whatever
 * the llvmpipe thread count; another seed gives other frames. */
static void frames_are_deterministic(void **state)
{
    (void)state;
    if (same_identity != 1) skip(); /* --exact needs the baselines' Mesa */
    assert_int_equal(golden(NULL, "--exact --backend egl --quiet"), 0);
    assert_int_equal(golden("LP_NUM_THREADS=0", "--exact --quiet"), 0);
    assert_int_equal(golden("LP_NUM_THREADS=1", "--exact --quiet"), 0);
    assert_int_equal(golden("LP_NUM_THREADS=3", "--exact --quiet"), 0);
    assert_int_equal(golden("LP_NATIVE_VECTOR_WIDTH=128", "--exact --quiet"), 0);
    assert_int_equal(golden(NULL, "--set sim.seed=4 --quiet --out " OUT "/seed4"), 1);
    for (int i = 0; i < NCASES; i++) assert_true(case_failed(CASES[i]));
}

/* 128-bit llvmpipe vectors change GL_RENDERER ("..., 128 bits"), so this
 * is a genuinely different identity: the check must notice, say so, take
 * the tolerant path, and (the pixels being the same) pass. */
static void other_identity_takes_the_tolerant_path(void **state)
{
    (void)state;
    if (same_identity != 1) skip();
    assert_int_equal(golden("LP_NATIVE_VECTOR_WIDTH=128", "--out " OUT "/v128 side_moderate"), 0);
    assert_non_null(
        strstr(output, "golden side_moderate: tolerant path (renderer identity differs from the baseline)"));
    assert_non_null(strstr(output, "128 bits"));
}

/* A failure leaves the new frame and a diff picture, and says how to look. */
static void failure_writes_frame_and_diff(void **state)
{
    (void)state;
    const char *newp = OUT "/fail/side_moderate/frame-00.new.png";
    const char *diffp = OUT "/fail/side_moderate/frame-00.diff.png";
    remove(newp);
    remove(diffp);
    assert_int_equal(golden(NULL, "--mutate hide-umbilical --out " OUT "/fail side_moderate"), 1);
    assert_non_null(strstr(output, "see: glidesim compare tests/golden/side_moderate/frame-00.png " OUT
                                   "/fail/side_moderate/frame-00.new.png --diff"));
    gs_image a, d;
    assert_int_equal(gs_image_load_png(&a, newp, NULL), 0);
    assert_int_equal(gs_image_load_png(&d, diffp, NULL), 0);
    assert_int_equal(a.width, 192);
    assert_int_equal(d.height, 108);
    long red = 0;
    for (long i = 0; i < (long)d.width * d.height; i++)
        if (d.rgba[i * 4] == 255 && d.rgba[i * 4 + 2] == 0) red++;
    assert_true(red > 10); /* the cable's pixels are marked */
    gs_image_free(&a);
    gs_image_free(&d);
}

static void copy_file(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb"), *b = fopen(to, "wb");
    assert_non_null(a);
    assert_non_null(b);
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, a)) > 0) assert_int_equal(fwrite(buf, 1, n, b), n);
    fclose(a);
    fclose(b);
}

static long file_text(const char *path, char *buf, long cap)
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    long n = (long)fread(buf, 1, (size_t)cap - 1, f);
    buf[n] = '\0';
    fclose(f);
    return n;
}

/* Without a baseline the check refuses (exit 2) and names --update; --update
 * makes one, the same hashes as the committed one on this identity, and the
 * check then passes. Checks never touch tests/golden. */
static void baselines_change_only_with_update(void **state)
{
    (void)state;
    static char before[8192], after[8192], made[8192];
    assert_true(file_text("tests/golden/follow_calm/baseline.json", before, sizeof before) > 0);
    mkdir(OUT, 0777);
    mkdir(OUT "/dir", 0777);
    mkdir(OUT "/dir/follow_calm", 0777);
    remove(OUT "/dir/follow_calm/baseline.json");
    copy_file("tests/golden/follow_calm/scene.yaml", OUT "/dir/follow_calm/scene.yaml");
    assert_int_equal(golden(NULL, "--dir " OUT "/dir"), 2);
    assert_non_null(strstr(output, "glidesim golden --update --dir " OUT "/dir follow_calm"));
    assert_int_equal(golden(NULL, "--dir " OUT "/dir --update"), 0);
    assert_int_equal(golden(NULL, "--dir " OUT "/dir --out " OUT "/dir-out"), 0);
    assert_true(file_text(OUT "/dir/follow_calm/baseline.json", made, sizeof made) > 0);
    if (same_identity == 1) {
        const char *fa = strstr(before, "\"frames\""), *fb = strstr(made, "\"frames\"");
        assert_non_null(fa);
        assert_non_null(fb);
        assert_string_equal(fa, fb);
    }
    assert_true(file_text("tests/golden/follow_calm/baseline.json", after, sizeof after) > 0);
    assert_string_equal(before, after);
}

static void bad_input_exits_2(void **state)
{
    (void)state;
    assert_int_equal(golden(NULL, "--mutate bogus"), 2);
    assert_int_equal(golden(NULL, "--dir " OUT "/does-not-exist"), 2);
    assert_int_equal(golden(NULL, "--update --mutate move-float"), 2);
    assert_int_equal(golden(NULL, "--move-cm abc"), 2);
    assert_int_equal(golden(NULL, "no_such_case"), 2);
    assert_non_null(strstr(output, "no case 'no_such_case'"));
    mkdir(OUT "/bad", 0777);
    mkdir(OUT "/bad/broken", 0777);
    FILE *f = fopen(OUT "/bad/broken/scene.yaml", "w");
    assert_non_null(f);
    fputs("sim:\n  duration_s: 2\nrender:\n  camera: sideways\n", f);
    fclose(f);
    copy_file("tests/golden/follow_calm/baseline.json", OUT "/bad/broken/baseline.json");
    assert_int_equal(golden(NULL, "--dir " OUT "/bad"), 2);
    assert_non_null(strstr(output, "scene.yaml"));
    assert_non_null(strstr(output, "render.camera"));
}

int main(void)
{
    mkdir(GS_TEST_BINARY_DIR "/Testing", 0777);
    mkdir(GS_TEST_BINARY_DIR "/Testing/Temporary", 0777);
    mkdir(OUT, 0777);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(unchanged_scenes_pass),
        cmocka_unit_test(mutations_fail_on_both_paths),
        cmocka_unit_test(one_frame_later_is_the_next_frame),
        cmocka_unit_test(frames_are_deterministic),
        cmocka_unit_test(other_identity_takes_the_tolerant_path),
        cmocka_unit_test(failure_writes_frame_and_diff),
        cmocka_unit_test(baselines_change_only_with_update),
        cmocka_unit_test(bad_input_exits_2),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
