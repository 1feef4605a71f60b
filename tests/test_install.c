/* test_install: the installed program does not depend on where it was
 * built (docs/install.md). cmake --install into a temporary prefix, the
 * prefix then moved elsewhere, and the source and build trees hidden (empty
 * tmpfs mounted over them in a private mount namespace): from a folder with
 * no scenes or assets, the installed glidesim runs a shipped scene (taking
 * the default vehicle from its share/glidesim), renders through its render
 * module and plots through its plot module. The .deb built by CPack holds the same layout, its Depends
 * name the libraries of the modules, and the program unpacked from it runs. */
#define _GNU_SOURCE
#include <setjmp.h>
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

static int sh(const char *fmt, ...)
{
    char cmd[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void fresh_tmp(char *dir, size_t size)
{
    snprintf(dir, size, "/tmp/glidesim-install-XXXXXX");
    assert_non_null(mkdtemp(dir));
}

/* The commands run inside the hidden tree, as a script; each writes its
 * exit status to work/NAME.status. */
static void write_script(const char *tmp, const char *prefix)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/inside.sh", tmp);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(
        f,
        "set -u\n"
        "cd '%s/work' || exit 90\n"
        "test -e '%s/CMakeLists.txt' && exit 91\n"
        "test -e '%s/CMakeCache.txt' && exit 92\n"
        "G='%s/bin/glidesim'; D='%s/share/glidesim'\n"
        "$G run \"$D/scenes/paper/turning_B.yaml\" --set sim.duration_s=2 -q -o run 2>run.err; echo $? >run.status\n"
        "grep -q \"\\\"file\\\": \\\"$D/assets/vehicles/paper_2025.yaml\\\"\" run/summary.json; echo $? "
        ">vehicle.status\n"
        "$G render \"$D/scenes/demo.yaml\" --set sim.duration_s=0.2 --set render.width=160 "
        "--set render.height=90 -q -o render 2>render.err; echo $? >render.status\n"
        "test -s render/demo.mp4; echo $? >mp4.status\n"
        "$G plot run --figure trajectory -o traj.png 2>plot.err; echo $? >plot.status\n",
        tmp, PROJECT_SOURCE_DIR, GS_TEST_BINARY_DIR, prefix, prefix);
    fclose(f);
}

static void expect_status(const char *tmp, const char *name)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/work/%s.status", tmp, name);
    char *s = cli_read_file(path, NULL);
    if (!s) fail_msg("%s: no status (the script stopped before it)", name);
    if (atoi(s) != 0) {
        char err[1200];
        snprintf(err, sizeof err, "%s/work/%s.err", tmp, name);
        char *e = cli_read_file(err, NULL);
        fail_msg("%s: exit status %d; stderr: %s", name, atoi(s), e ? e : "(none)");
    }
    free(s);
}

/* Runs inside.sh with the source and build trees covered by empty tmpfs
 * (as root, or in a user namespace where the kernel allows one). Returns
 * the script's status, or -2 if no mount namespace can be had. */
static int run_hidden(const char *tmp)
{
    const char *hide = "mount -t tmpfs none '" PROJECT_SOURCE_DIR "' && "
                       "{ test ! -d '" GS_TEST_BINARY_DIR "' || mount -t tmpfs none '" GS_TEST_BINARY_DIR "'; }";
    if (sh("unshare --mount --propagation private true 2>/dev/null") == 0)
        return sh("unshare --mount --propagation private sh -c \"%s && sh '%s/inside.sh'\"", hide, tmp);
    if (sh("unshare --map-root-user --mount true 2>/dev/null") == 0)
        return sh("unshare --map-root-user --mount sh -c \"%s && sh '%s/inside.sh'\"", hide, tmp);
    return -2;
}

static void test_install_moved_and_hidden(void **state)
{
    (void)state;
    char tmp[64], stage[128], moved[128];
    fresh_tmp(tmp, sizeof tmp);
    snprintf(stage, sizeof stage, "%s/stage", tmp);
    snprintf(moved, sizeof moved, "%s/moved", tmp);
    assert_int_equal(
        sh("'%s' --install '%s' --prefix '%s' >'%s/install.log' 2>&1", CMAKE_COMMAND, GS_TEST_BINARY_DIR, stage, tmp),
        0);
    /* the prefix given at install time no longer exists */
    assert_int_equal(rename(stage, moved), 0);
    assert_int_equal(sh("mkdir '%s/work'", tmp), 0);
    write_script(tmp, moved);
    int rc = run_hidden(tmp);
    if (rc == -2) {
        sh("rm -rf '%s'", tmp);
        skip(); /* no mount namespace here: nothing can be hidden */
    }
    if (rc != 0) fail_msg("the script stopped with %d (90: no work folder, 91/92: trees not hidden)", rc);
    static const char *const steps[] = {"run", "vehicle", "render", "mp4", "plot"};
    for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++) expect_status(tmp, steps[i]);
    sh("rm -rf '%s'", tmp);
}

static void test_deb(void **state)
{
    (void)state;
    if (sh("command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null") != 0) skip();
    char tmp[64];
    fresh_tmp(tmp, sizeof tmp);
    assert_int_equal(sh("cd '%s' && '%s' -G DEB --config '%s/CPackConfig.cmake' -B '%s/deb' >'%s/cpack.log' 2>&1", tmp,
                        CPACK_COMMAND, GS_TEST_BINARY_DIR, tmp, tmp),
                     0);
    char deb[1200];
    snprintf(deb, sizeof deb, "$(ls '%s'/deb/glidesim_*.deb)", tmp);
    /* Depends computed from the program and the modules */
    static const char *const deps[] = {"libyaml-0-2", "libpng16-16",     "libosmesa6", "libavcodec59",
                                       "libcairo2",   "libgl1-mesa-dri", "libnetcdf19"};
    for (size_t i = 0; i < sizeof deps / sizeof deps[0]; i++)
        if (sh("dpkg-deb -f %s Depends | grep -q '%s'", deb, deps[i]))
            fail_msg("the package does not depend on %s", deps[i]);
    static const char *const files[] = {"./usr/bin/glidesim",
                                        "./usr/lib/glidesim/glidesim-render.so",
                                        "./usr/lib/glidesim/glidesim-plot.so",
                                        "./usr/lib/glidesim/glidesim-netcdf.so",
                                        "./usr/share/glidesim/scenes/paper/turning_B.yaml",
                                        "./usr/share/glidesim/assets/vehicles/paper_2025.yaml"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        if (sh("dpkg-deb -c %s | grep -q ' %s$'", deb, files[i])) fail_msg("the package lacks %s", files[i]);
    /* unpacked anywhere, it runs */
    assert_int_equal(sh("dpkg-deb -x %s '%s/root'", deb, tmp), 0);
    assert_int_equal(sh("cd '%s' && root/usr/bin/glidesim run root/usr/share/glidesim/scenes/paper/turning_B.yaml "
                        "--set sim.duration_s=1 -q -o out && test -s out/timeseries.csv",
                        tmp),
                     0);
    sh("rm -rf '%s'", tmp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_install_moved_and_hidden),
        cmocka_unit_test(test_deb),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
