/* test_slurm_sweep: the shipped examples/slurm/sweep.sbatch on a real Slurm.
 * A private one-node cluster (munged, slurmctld, slurmd from Debian's
 * slurm-wlm and munge; tests/slurm_cluster.sh) is started, the tiny sweep is
 * submitted as a job array of 4 tasks plus the dependent merge job, and the
 * merged results.csv must equal the one a local `glidesim sweep -j 2` gives,
 * byte for byte. If the cluster cannot be started the test fails with the
 * daemons' reason: a machine without Slurm must not pass it. Needs root. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "cli_test_util.h"

#define TINY "tests/data/sweep_tiny.yaml"

static char g_cluster[1024];

static char *read_or_empty(const char *path)
{
    char *s = cli_read_file(path, NULL);
    return s ? s : strdup("");
}

static int start_cluster(void **state)
{
    (void)state;
    snprintf(g_cluster, sizeof g_cluster, "%s/slurm_cluster_%ld", GS_TEST_BINARY_DIR, (long)getpid());
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "tests/slurm_cluster.sh start '%s' > '%s.out' 2> '%s.err'", g_cluster, g_cluster,
             g_cluster);
    if (system(cmd) != 0) {
        char path[1100];
        snprintf(path, sizeof path, "%s.err", g_cluster);
        char *why = read_or_empty(path);
        fprintf(stderr, "could not start a one-node Slurm cluster:\n%s\n", why);
        free(why);
        return -1; /* cmocka fails the group */
    }
    snprintf(cmd, sizeof cmd, "%s/slurm.conf", g_cluster);
    setenv("SLURM_CONF", cmd, 1);
    return 0;
}

static int stop_cluster(void **state)
{
    (void)state;
    char cmd[2200];
    snprintf(cmd, sizeof cmd, "tests/slurm_cluster.sh stop '%s'", g_cluster);
    int rc = system(cmd);
    snprintf(cmd, sizeof cmd, "%s.out", g_cluster);
    unlink(cmd);
    snprintf(cmd, sizeof cmd, "%s.err", g_cluster);
    unlink(cmd);
    return rc == 0 ? 0 : -1;
}

static void test_array_and_merge_equal_local(void **state)
{
    (void)state;
    char ref_dir[1024], slurm_dir[1024];
    cli_fresh_dir("slurm_ref", ref_dir, sizeof ref_dir);
    const char *args[] = {"sweep", TINY, "-o", ref_dir, "-j", "2", "-q", NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    char path[1200];
    snprintf(path, sizeof path, "%s/results.csv", ref_dir);
    char *ref = cli_read_file(path, NULL);
    assert_non_null(ref);

    cli_fresh_dir("slurm_run", slurm_dir, sizeof slurm_dir);
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "WAIT=1 GLIDESIM='%s' examples/slurm/sweep.sbatch submit " TINY " '%s' 4 > '%s/submit.out' 2>&1",
             getenv("GLIDESIM"), slurm_dir, slurm_dir);
    int rc = system(cmd);
    snprintf(path, sizeof path, "%s/submit.out", slurm_dir);
    char *out = read_or_empty(path);
    if (rc != 0) fail_msg("sweep.sbatch submit failed (%d):\n%s", rc, out);
    /* "array ID merge ID": four task logs, one per slice, and the merge's */
    unsigned long array = 0, merge = 0;
    const char *ids = strstr(out, "array ");
    assert_non_null(ids);
    assert_int_equal(sscanf(ids, "array %lu merge %lu", &array, &merge), 2);
    for (int t = 0; t < 4; t++) {
        snprintf(path, sizeof path, "%s/glidesim-sweep-%lu_%d.out", slurm_dir, array, t);
        if (!cli_path_exists(path)) fail_msg("no log of array task %d (%s)", t, path);
    }
    snprintf(path, sizeof path, "%s/glidesim-merge-%lu.out", slurm_dir, merge);
    assert_true(cli_path_exists(path));

    snprintf(path, sizeof path, "%s/results.csv", slurm_dir);
    char *got = cli_read_file(path, NULL);
    if (!got) fail_msg("the merge job wrote no results.csv; submit said:\n%s", out);
    assert_string_equal(got, ref);
    free(got);
    free(out);
    free(ref);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_array_and_merge_equal_local),
    };
    return cmocka_run_group_tests(tests, start_cluster, stop_cluster);
}
