/* cli_test_util: see cli_test_util.h. fork/exec so that stdout and stderr
 * can be captured separately and the child's folder chosen. */
#define _POSIX_C_SOURCE 200809L
#include "cli_test_util.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

void cli_expect_status(const cli_result *r, int status)
{
    if (r->status != status) fail_msg("exit status %d, expected %d; stderr:\n%s", r->status, status, r->err);
}

char *cli_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (n + 1 >= cap) buf = realloc(buf, cap *= 2);
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        if (!got) break;
        n += got;
    }
    fclose(f);
    buf[n] = '\0';
    if (len) *len = n;
    return buf;
}

char *cli_read_in(const char *dir, const char *name, size_t *len)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    char *s = cli_read_file(path, len);
    if (!s) fail_msg("cannot read %s", path);
    return s;
}

int cli_path_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

int cli_dir_count(const char *path)
{
    DIR *d = opendir(path);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && strcmp(e->d_name, ".glidesim.lock")) n++;
    closedir(d);
    return n;
}

static void remove_tree(const char *path)
{
    DIR *d = opendir(path);
    if (!d) {
        unlink(path);
        return;
    }
    struct dirent *e;
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char sub[2048];
        snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
        remove_tree(sub);
    }
    closedir(d);
    rmdir(path);
}

const char *cli_fresh_dir(const char *name, char *buf, size_t size)
{
    char top[1024];
    snprintf(top, sizeof top, "%s/cli_tests", GS_TEST_BINARY_DIR);
    mkdir(top, 0777);
    snprintf(buf, size, "%s/%s", top, name);
    remove_tree(buf);
    mkdir(buf, 0777);
    return buf;
}

cli_result cli_run(const char *cwd, const char *const *args)
{
    cli_result r = {-1, NULL, NULL};
    const char *exe = getenv("GLIDESIM");
    if (!exe || !exe[0]) {
        fprintf(stderr, "GLIDESIM is not set (run the tests through ctest)\n");
        abort();
    }
    char out_path[1024], err_path[1024];
    snprintf(out_path, sizeof out_path, "%s/cli_tests/child.%d.out", GS_TEST_BINARY_DIR, (int)getpid());
    snprintf(err_path, sizeof err_path, "%s/cli_tests/child.%d.err", GS_TEST_BINARY_DIR, (int)getpid());
    char top[1024];
    snprintf(top, sizeof top, "%s/cli_tests", GS_TEST_BINARY_DIR);
    mkdir(top, 0777);
    const char *argv[64];
    int n = 0;
    argv[n++] = exe;
    for (int i = 0; args[i] && n < 63; i++) argv[n++] = args[i];
    argv[n] = NULL;
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        int fo = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        int fe = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fo < 0 || fe < 0) _exit(127);
        dup2(fo, 1);
        dup2(fe, 2);
        if (cwd && chdir(cwd)) _exit(127);
        execv(exe, (char *const *)argv);
        _exit(127);
    }
    int st = 0;
    if (pid > 0 && waitpid(pid, &st, 0) == pid && WIFEXITED(st)) r.status = WEXITSTATUS(st);
    r.out = cli_read_file(out_path, NULL);
    r.err = cli_read_file(err_path, NULL);
    if (!r.out) r.out = calloc(1, 1);
    if (!r.err) r.err = calloc(1, 1);
    unlink(out_path);
    unlink(err_path);
    return r;
}

void cli_result_free(cli_result *r)
{
    free(r->out);
    free(r->err);
    r->out = r->err = NULL;
}

pid_t cli_spawn(const char *const *args, const char *err_path)
{
    const char *exe = getenv("GLIDESIM");
    if (!exe || !exe[0]) abort();
    const char *argv[64];
    int n = 0;
    argv[n++] = exe;
    for (int i = 0; args[i] && n < 63; i++) argv[n++] = args[i];
    argv[n] = NULL;
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        int fo = open("/dev/null", O_WRONLY);
        int fe = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fo < 0 || fe < 0) _exit(127);
        dup2(fo, 1);
        dup2(fe, 2);
        execv(exe, (char *const *)argv);
        _exit(127);
    }
    return pid;
}

int cli_wait(pid_t pid)
{
    int st = 0;
    if (waitpid(pid, &st, 0) != pid) return -1;
    if (WIFEXITED(st)) return WEXITSTATUS(st);
    if (WIFSIGNALED(st)) return 1000 + WTERMSIG(st);
    return -1;
}

void cli_sleep(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    nanosleep(&ts, NULL);
}

int cli_wait_for_file(const char *path, const char *needle, double timeout_s)
{
    for (double t = 0; t < timeout_s; t += 0.01) {
        char *txt = cli_read_file(path, NULL);
        int found = txt && strstr(txt, needle);
        free(txt);
        if (found) return 0;
        cli_sleep(0.01);
    }
    return -1;
}

int cli_staging_left(const char *dir)
{
    char parent[1024];
    snprintf(parent, sizeof parent, "%s", dir);
    char *slash = strrchr(parent, '/');
    assert_non_null(slash);
    *slash = '\0';
    char prefix[300];
    snprintf(prefix, sizeof prefix, ".%s.glidesim-staging.", slash + 1);
    DIR *d = opendir(parent);
    assert_non_null(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) n += !strncmp(e->d_name, prefix, strlen(prefix));
    closedir(d);
    return n;
}
