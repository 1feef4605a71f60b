/* sweep_dir: see sweep_dir.h. */
#define _XOPEN_SOURCE   700 /* nftw */
#define _DEFAULT_SOURCE     /* flock */
#include "sweep_dir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    remove(path);
    return 0;
}

void gs_sweep_remove_tree(const char *path)
{
    struct stat st;
    if (lstat(path, &st)) return;
    nftw(path, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

int gs_sweep_dir_install(const char *staging, const char *final, gs_error *err)
{
    struct stat st;
    if (lstat(final, &st) == 0) {
        /* move the old attempt aside first: the rename below must not fail
         * on a non-empty folder, and the swap stays one rename */
        char old[1300];
        snprintf(old, sizeof old, "%s.old-%ld", final, (long)getpid());
        if (rename(final, old))
            return gs_error_set(err, GS_ERR_IO, final, 0, NULL, "cannot replace: %s", strerror(errno));
        if (rename(staging, final)) {
            int e = errno;
            rename(old, final);
            return gs_error_set(err, GS_ERR_IO, final, 0, NULL, "cannot install the case: %s", strerror(e));
        }
        gs_sweep_remove_tree(old);
        return 0;
    }
    if (rename(staging, final))
        return gs_error_set(err, GS_ERR_IO, final, 0, NULL, "cannot install the case: %s", strerror(errno));
    return 0;
}

int gs_sweep_write_text(const char *path, const char *buf, size_t len, gs_error *err)
{
    gs_atomic_file af;
    if (gs_atomic_open(&af, path, err)) return -1;
    if (len && fwrite(buf, 1, len, af.f) != len) {
        gs_atomic_abort(&af);
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "write error");
    }
    if (gs_atomic_commit(&af, err)) {
        gs_atomic_abort(&af);
        return -1;
    }
    return 0;
}

char *gs_sweep_read_text(const char *path, size_t *len_out)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t len = 0, cap = 4096;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + len, 1, cap - len - 1, f)) > 0) {
        len += got;
        if (cap - len - 1 == 0) {
            char *b = realloc(buf, cap * 2);
            if (!b) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = b;
            cap *= 2;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        free(buf);
        return NULL;
    }
    buf[len] = '\0';
    if (len_out) *len_out = len;
    return buf;
}

/* Opens path and flocks it; the descriptor is kept open (and not inherited
 * by the case processes' exec, which never happens) for the process's life. */
static int lock_file(const char *path, int how, gs_error *err)
{
    int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot open the lock: %s", strerror(errno));
    if (flock(fd, how | LOCK_NB)) {
        close(fd);
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL,
                            "another glidesim sweep is working in this folder (its lock is held)");
    }
    return 0;
}

int gs_sweep_lock(const char *dir, int shard_k, int shard_n, gs_error *err)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/.lock", dir);
    if (shard_n == 0) return lock_file(path, LOCK_EX, err);
    if (lock_file(path, LOCK_SH, err)) return -1;
    snprintf(path, sizeof path, "%s/.lock-shard-%d-of-%d", dir, shard_k, shard_n);
    return lock_file(path, LOCK_EX, err);
}

void gs_sweep_remove_stale(const char *dir, int (*mine)(const char *id, void *user), void *user)
{
    char cases[1200];
    snprintf(cases, sizeof cases, "%s/cases", dir);
    DIR *d = opendir(cases);
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *name = e->d_name;
        const char *tmp = strstr(name, ".tmp-");
        const char *old = strstr(name, ".old-");
        const char *cut = tmp ? tmp : old;
        if (!cut) continue;
        char id[64];
        const char *start = name[0] == '.' ? name + 1 : name;
        size_t len = (size_t)(cut - start);
        if (cut < start || len == 0 || len >= sizeof id) continue;
        memcpy(id, start, len);
        id[len] = '\0';
        if (!mine(id, user)) continue;
        char path[1500];
        snprintf(path, sizeof path, "%s/%s", cases, name);
        gs_sweep_remove_tree(path);
    }
    closedir(d);
}
