/* test_plot_cli: `glidesim plot` as a user meets it, through gs_cmd_plot
 * linked in directly: exit status 0/2, the error text on stderr naming the
 * file, line and the valid figure names, and no output file left behind by
 * a failure. When the built glidesim is at $GLIDESIM, the same command runs
 * twice as a process to check that separate runs write identical SVG. */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmocka.h>

#include "commands.h"
#include "plot.h"
#include "test_plot_fixture.h"

typedef struct cli_fx {
    char *tmp;
    char run_a[600], run_b[600], errfile[600];
} cli_fx;

static int setup(void **state)
{
    cli_fx *f = calloc(1, sizeof *f);
    f->tmp = fixture_tmpdir();
    fixture_desc d = {.duration_s = 60};
    snprintf(f->run_a, sizeof f->run_a, "%s/run_A", f->tmp);
    snprintf(f->run_b, sizeof f->run_b, "%s/run_B", f->tmp);
    snprintf(f->errfile, sizeof f->errfile, "%s/stderr.txt", f->tmp);
    fixture_write(f->run_a, &d);
    d.radius_m = 10;
    fixture_write(f->run_b, &d);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    cli_fx *f = *state;
    fixture_rm_rf(f->tmp);
    free(f->tmp);
    free(f);
    return 0;
}

/* Runs gs_cmd_plot with stderr captured into *msg (caller frees); argc
 * counts argv[0] ("plot"), so argc - 1 strings follow. */
static int run_plot(cli_fx *f, char **msg, int argc, ...)
{
    char *argv[32];
    va_list ap;
    va_start(ap, argc);
    argv[0] = "plot";
    for (int i = 1; i < argc && i < 31; i++) argv[i] = va_arg(ap, char *);
    va_end(ap);
    argv[argc] = NULL;
    fflush(stderr);
    int saved = dup(2);
    int fd = open(f->errfile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    close(fd);
    int rc = gs_cmd_plot(argc, argv);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    *msg = fixture_read(f->errfile, NULL);
    return rc;
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

/* No stray temporary files next to the outputs. */
static int tmp_files_in(const char *dir)
{
    char cmd[800];
    snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -c '\\.tmp-' > '%s/count.txt'", dir, dir);
    if (system(cmd) == -1) return -1;
    char path[700];
    snprintf(path, sizeof path, "%s/count.txt", dir);
    char *c = fixture_read(path, NULL);
    int n = c ? atoi(c) : -1;
    free(c);
    return n;
}

static void test_success_png(void **state)
{
    cli_fx *f = *state;
    char out[700], *msg;
    snprintf(out, sizeof out, "%s/fig.png", f->tmp);
    int rc = run_plot(f, &msg, 11, f->run_a, f->run_b, "--figure", "trajectory", "-o", out, "--size", "100x80", "--dpi",
                      "100");
    if (rc != 0) fail_msg("exit %d: %s", rc, msg);
    free(msg);
    size_t len;
    unsigned char *png = (unsigned char *)fixture_read(out, &len);
    assert_non_null(png);
    assert_memory_equal(png, "\x89PNG", 4);
    /* 100 x 80 mm at 100 dpi: 393.7 x 315.0 px */
    assert_int_equal(png[16] << 24 | png[17] << 16 | png[18] << 8 | png[19], 394);
    assert_int_equal(png[20] << 24 | png[21] << 16 | png[22] << 8 | png[23], 315);
    free(png);
    assert_int_equal(tmp_files_in(f->tmp), 0);
}

static void test_help(void **state)
{
    cli_fx *f = *state;
    char *msg;
    assert_int_equal(run_plot(f, &msg, 2, "--help"), 0);
    free(msg);
}

static void test_unknown_figure(void **state)
{
    cli_fx *f = *state;
    char out[700], *msg;
    snprintf(out, sizeof out, "%s/x.svg", f->tmp);
    assert_int_equal(run_plot(f, &msg, 6, f->run_a, "--figure", "speed", "-o", out), 2);
    assert_non_null(strstr(msg, "unknown figure 'speed'"));
    /* lists the valid names */
    assert_non_null(strstr(msg, "trajectory"));
    assert_non_null(strstr(msg, "heading-error"));
    assert_non_null(strstr(msg, "surge-speed"));
    free(msg);
    assert_false(exists(out));
}

static void test_bad_run_folders(void **state)
{
    cli_fx *f = *state;
    char out[700], dir[700], path[800], want[900], *msg;
    snprintf(out, sizeof out, "%s/bad.svg", f->tmp);

    /* missing folder: the message names the file it looked for */
    snprintf(dir, sizeof dir, "%s/no_such_run", f->tmp);
    assert_int_equal(run_plot(f, &msg, 6, dir, "--figure", "heading", "-o", out), 2);
    snprintf(want, sizeof want, "%s/timeseries.csv: cannot open", dir);
    if (!strstr(msg, want)) fail_msg("message '%s' lacks '%s'", msg, want);
    free(msg);

    /* malformed CSV: file and line */
    snprintf(dir, sizeof dir, "%s/truncated", f->tmp);
    fixture_desc d = {.duration_s = 1};
    fixture_write(dir, &d);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    FILE *fp = fopen(path, "a");
    fputs("11.1,0,0\n", fp);
    fclose(fp);
    assert_int_equal(run_plot(f, &msg, 6, dir, "--figure", "heading", "-o", out), 2);
    snprintf(want, sizeof want, "%s:13:", path); /* header + 11 rows + the bad one */
    if (!strstr(msg, want)) fail_msg("message '%s' lacks '%s'", msg, want);
    free(msg);

    /* unparsable summary.json */
    snprintf(dir, sizeof dir, "%s/bad_summary", f->tmp);
    fixture_write(dir, &d);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    fp = fopen(path, "w");
    fputs("{\"seed\": 1", fp);
    fclose(fp);
    assert_int_equal(run_plot(f, &msg, 6, dir, "--figure", "heading", "-o", out), 2);
    if (!strstr(msg, "summary.json:1:")) fail_msg("message '%s' lacks summary.json:1:", msg);
    free(msg);

    /* heading-error of a turning run: input error, no output */
    assert_int_equal(run_plot(f, &msg, 6, f->run_a, "--figure", "heading-error", "-o", out), 2);
    assert_non_null(strstr(msg, "heading target"));
    free(msg);
    assert_false(exists(out));
    assert_int_equal(tmp_files_in(f->tmp), 0);
}

static void test_bad_options(void **state)
{
    cli_fx *f = *state;
    char out[700], *msg;
    snprintf(out, sizeof out, "%s/o.svg", f->tmp);
    assert_int_equal(run_plot(f, &msg, 6, f->run_a, "--figure", "heading", "-o", "x.jpg"), 2);
    assert_non_null(strstr(msg, ".png, .svg or .pdf"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 8, f->run_a, "--figure", "heading", "-o", out, "--size", "160"), 2);
    assert_non_null(strstr(msg, "--size"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 8, f->run_a, "--figure", "heading", "-o", out, "--dpi", "-3"), 2);
    free(msg);
    /* each within its documented limits, together beyond what a PNG may be
     * (32767 px a side, 2^28 pixels): refused up front with the largest dpi
     * that fits, 500 mm at 832 dpi being 16378 px a side, 2.68e8 pixels */
    char png[700];
    snprintf(png, sizeof png, "%s/big.png", f->tmp);
    assert_int_equal(
        run_plot(f, &msg, 10, f->run_a, "--figure", "heading", "-o", png, "--size", "500x500", "--dpi", "2400"), 2);
    assert_non_null(strstr(msg, "47244x47244 pixel PNG"));
    assert_non_null(strstr(msg, "--dpi 832 or less"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 8, f->run_a, "--figure", "heading", "-o", out, "--time", "50:10"), 2);
    assert_non_null(strstr(msg, "--time"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 8, f->run_a, "--figure", "heading", "-o", out, "--body", "glider"), 2);
    assert_non_null(strstr(msg, "--body"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 4, f->run_a, "-o", out), 2);
    assert_non_null(strstr(msg, "--figure"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 5, "--figure", "heading", "-o", out), 2);
    assert_non_null(strstr(msg, "no run folder"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 9, f->run_a, "--figure", "heading", "-o", out, "--label", "a", "--label"), 2);
    assert_non_null(strstr(msg, "needs a value"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 10, f->run_a, "--figure", "heading", "-o", out, "--label", "a", "--label", "b"),
                     2);
    assert_non_null(strstr(msg, "label"));
    free(msg);
    assert_int_equal(run_plot(f, &msg, 6, f->run_a, "--figure", "heading", "--bogus", out), 2);
    free(msg);
    assert_false(exists(out));
}

/* Two separate processes, same input: byte-identical SVG. */
static void test_process_determinism(void **state)
{
    cli_fx *f = *state;
    const char *exe = getenv("GLIDESIM");
    if (!exe || access(exe, X_OK) != 0) {
        printf("  (GLIDESIM not built: process check skipped, in-process check still runs)\n");
        return;
    }
    char out[2][700];
    for (int i = 0; i < 2; i++) {
        snprintf(out[i], sizeof out[i], "%s/p%d.svg", f->tmp, i);
        pid_t pid = fork();
        if (pid == 0) {
            execl(exe, exe, "plot", f->run_a, f->run_b, "--figure", "heading", "-o", out[i], "--label", "A", "--label",
                  "B", (char *)NULL);
            _exit(127);
        }
        int st;
        waitpid(pid, &st, 0);
        assert_true(WIFEXITED(st));
        assert_int_equal(WEXITSTATUS(st), 0);
    }
    size_t n0, n1;
    char *a = fixture_read(out[0], &n0), *b = fixture_read(out[1], &n1);
    assert_int_equal(n0, n1);
    assert_memory_equal(a, b, n0);
    free(a);
    free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_success_png),    cmocka_unit_test(test_help),
        cmocka_unit_test(test_unknown_figure), cmocka_unit_test(test_bad_run_folders),
        cmocka_unit_test(test_bad_options),    cmocka_unit_test(test_process_determinism),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
