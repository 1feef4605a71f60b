/* test_plot_report: `glidesim report` end to end with one seed (a few
 * seconds): the page links every figure and every linked file exists with
 * the figure's content type, the tables carry the paper's values beside
 * ours, nothing is fetched from the network, and bad options exit 2 without
 * writing a page. Runs the built executable ($GLIDESIM). */
#define _POSIX_C_SOURCE 200809L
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

#include "test_plot_fixture.h"

static int run(const char *const *args)
{
    pid_t pid = fork();
    if (pid == 0) {
        /* progress lines would only clutter the test log */
        if (!freopen("/dev/null", "w", stderr)) _exit(126);
        execv(args[0], (char *const *)args);
        _exit(127);
    }
    int st;
    waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static const char *exe(void)
{
    const char *e = getenv("GLIDESIM");
    if (!e || access(e, X_OK) != 0) fail_msg("GLIDESIM is not set to the built glidesim");
    return e;
}

static void test_report_page(void **state)
{
    (void)state;
    char *tmp = fixture_tmpdir();
    char out[600];
    snprintf(out, sizeof out, "%s/report", tmp);
    const char *args[] = {exe(), "report", "-o", out, "--seeds", "1", "--quiet", NULL};
    assert_int_equal(run(args), 0);
    char path[900];
    snprintf(path, sizeof path, "%s/index.html", out);
    char *html = fixture_read(path, NULL);
    assert_non_null(html);

    /* every <img> and link into figures/ points at a file of the right kind */
    int imgs = 0, links = 0;
    for (const char *p = strstr(html, "\"figures/"); p; p = strstr(p + 1, "\"figures/")) {
        p++; /* an attribute value: "figures/..." */
        const char *q = strchr(p, '"');
        assert_non_null(q);
        char rel[256];
        snprintf(rel, sizeof rel, "%.*s", (int)(q - p), p);
        snprintf(path, sizeof path, "%s/%s", out, rel);
        size_t len = 0;
        char *data = fixture_read(path, &len);
        if (!data) fail_msg("index.html links %s, which is missing", rel);
        const char *ext = strrchr(rel, '.');
        if (!strcmp(ext, ".png"))
            assert_memory_equal(data, "\x89PNG", 4);
        else if (!strcmp(ext, ".pdf"))
            assert_memory_equal(data, "%PDF", 4);
        else if (!strcmp(ext, ".svg"))
            assert_non_null(strstr(data, "<svg"));
        else
            fail_msg("unexpected figure file %s", rel);
        free(data);
        links++;
        if (p >= html + 9 && !strncmp(p - 5, "src=\"", 5)) imgs++;
    }
    /* Figures 7-19, three extras and seven umbilical figures, each shown once
     * and linked as SVG, PDF, PNG */
    assert_int_equal(imgs, 23);
    assert_int_equal(links, 23 * 4);
    for (int fig = 7; fig <= 19; fig++) {
        char want[64];
        snprintf(want, sizeof want, "Paper Figure %d.", fig);
        if (!strstr(html, want)) fail_msg("no %s in the page", want);
    }
    /* the paper's numbers are beside ours: Table 6 condition A +20 deg
     * (u 0.162, u std 0.084), Table 7 condition D (SF MAE 1.67, MV 0.048 as printed),
     * the longitudinal 0.161 m/s */
    assert_non_null(strstr(html, "<td class=\"paper\">0.162</td>"));
    assert_non_null(strstr(html, "<td class=\"paper\">0.084</td>"));
    assert_non_null(strstr(html, "<td class=\"paper\">1.67</td>"));
    assert_non_null(strstr(html, "<td class=\"paper\">0.048</td>"));
    assert_non_null(strstr(html, "paper 0.161 m/s"));
    /* offline: no scripts, nothing fetched from anywhere */
    assert_null(strstr(html, "<script"));
    assert_null(strstr(html, "src=\"http"));
    assert_null(strstr(html, "href=\"http"));
    assert_null(strstr(html, "@import"));
    /* the run folders behind the figures are complete */
    snprintf(path, sizeof path, "%s/runs/heading_D/summary.json", out);
    char *sum = fixture_read(path, NULL);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\"heading\""));
    free(sum);
    /* the umbilical section: its figures, and the cable records they come from */
    assert_non_null(strstr(html, "The umbilical: conditions A and B"));
    assert_non_null(strstr(html, "\"figures/umbilical_kymograph_B.png\""));
    assert_non_null(strstr(html, "\"figures/rainflow.svg\""));
    snprintf(path, sizeof path, "%s/runs/turning_B/umbilical.nc", out);
    size_t nc_len = 0;
    char *nc = fixture_read(path, &nc_len);
    assert_non_null(nc);
    assert_true(nc_len > 1000 && !memcmp(nc, "\x89HDF", 4));
    free(nc);
    free(html);
    fixture_rm_rf(tmp);
    free(tmp);
}

static void test_report_bad_options(void **state)
{
    (void)state;
    char *tmp = fixture_tmpdir();
    char out[600], page[700];
    snprintf(out, sizeof out, "%s/r", tmp);
    snprintf(page, sizeof page, "%s/index.html", out);
    const char *a1[] = {exe(), "report", "-o", out, "--seeds", "0", NULL};
    assert_int_equal(run(a1), 2);
    const char *a2[] = {exe(), "report", "-o", out, "--scenes", "/nonexistent/scenes", NULL};
    assert_int_equal(run(a2), 2);
    const char *a3[] = {exe(), "report", "-o", out, "--bogus", NULL};
    assert_int_equal(run(a3), 2);
    const char *a4[] = {exe(), "report", "-o", out, "--set", "sea.hs_m=2", NULL};
    assert_int_equal(run(a4), 2);
    assert_int_equal(access(page, F_OK), -1);
    fixture_rm_rf(tmp);
    free(tmp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_report_bad_options),
        cmocka_unit_test(test_report_page),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
