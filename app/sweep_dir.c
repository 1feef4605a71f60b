/* sweep_dir: see sweep_dir.h. */
#define _XOPEN_SOURCE   700 /* nftw */
#define _DEFAULT_SOURCE     /* flock */
#include "sweep_dir.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"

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
    snprintf(path, sizeof path, "%s/.glidesim-sweep.lock", dir);
    if (shard_n == 0) return lock_file(path, LOCK_EX, err);
    if (lock_file(path, LOCK_SH, err)) return -1;
    snprintf(path, sizeof path, "%s/.glidesim-sweep.lock-shard-%d-of-%d", dir, shard_k, shard_n);
    return lock_file(path, LOCK_EX, err);
}
