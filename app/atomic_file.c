/* atomic_file: see atomic_file.h. POSIX (mkstemp, fsync, rename). */
#define _POSIX_C_SOURCE 200809L
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int gs_atomic_open(gs_atomic_file *af, const char *path, gs_error *err)
{
    memset(af, 0, sizeof *af);
    if (strlen(path) >= sizeof af->path) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "path too long");
    snprintf(af->path, sizeof af->path, "%s", path);
    snprintf(af->tmp_path, sizeof af->tmp_path, "%s.tmp-XXXXXX", path);
    int fd = mkstemp(af->tmp_path);
    if (fd < 0) {
        int e = errno;
        af->tmp_path[0] = '\0';
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot create: %s", strerror(e));
    }
    /* mkstemp makes 0600; outputs are ordinary files (0666 less umask). */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    af->f = fdopen(fd, "wb");
    if (!af->f) {
        int e = errno;
        close(fd);
        unlink(af->tmp_path);
        af->tmp_path[0] = '\0';
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot open: %s", strerror(e));
    }
    return 0;
}

int gs_atomic_commit(gs_atomic_file *af, gs_error *err)
{
    if (!af->f) return gs_error_set(err, GS_ERR_IO, af->path, 0, NULL, "not open");
    int bad = ferror(af->f) || fflush(af->f) != 0;
    int e = errno;
    if (!bad && fsync(fileno(af->f)) != 0) bad = 1, e = errno;
    if (fclose(af->f) != 0 && !bad) bad = 1, e = errno;
    af->f = NULL;
    if (!bad && rename(af->tmp_path, af->path) != 0) bad = 1, e = errno;
    if (bad) {
        unlink(af->tmp_path);
        af->tmp_path[0] = '\0';
        return gs_error_set(err, GS_ERR_IO, af->path, 0, NULL, "cannot write: %s", e ? strerror(e) : "write error");
    }
    af->tmp_path[0] = '\0';
    return 0;
}

void gs_atomic_abort(gs_atomic_file *af)
{
    if (af->f) fclose(af->f);
    af->f = NULL;
    if (af->tmp_path[0]) unlink(af->tmp_path);
    af->tmp_path[0] = '\0';
}

int gs_make_dirs(const char *path, gs_error *err)
{
    char buf[1024];
    if (!path[0] || strlen(path) >= sizeof buf) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "bad folder name");
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1;; p++) {
        if (*p != '/' && *p != '\0') continue;
        char saved = *p;
        *p = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return gs_error_set(err, GS_ERR_IO, buf, 0, NULL, "cannot create folder: %s", strerror(errno));
        *p = saved;
        if (!saved) break;
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "not a folder");
    return 0;
}
