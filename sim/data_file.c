/* data_file: see data_file.h. POSIX open/fstat. */
#define _POSIX_C_SOURCE 200809L
#include "data_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *kind_of(mode_t m)
{
    if (S_ISREG(m)) return NULL;
    if (S_ISDIR(m)) return "a folder";
    if (S_ISFIFO(m)) return "a FIFO (named pipe)";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

const char *gs_data_file_not_regular(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) return NULL;
    return kind_of(st.st_mode);
}

/* The line of the first NUL byte, 0 if none (or on a read error, which
 * the parser then meets itself). */
static int nul_line(FILE *f)
{
    char buf[65536];
    int line = 1;
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
        const char *z = memchr(buf, '\0', n);
        size_t upto = z ? (size_t)(z - buf) : n;
        for (size_t i = 0; i < upto; i++) line += buf[i] == '\n';
        if (z) return line;
    }
    return 0;
}

FILE *gs_data_file_open(const char *path, const char *key, gs_error *err)
{
    /* O_NONBLOCK: opening a FIFO must not wait for a writer */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        gs_error_set(err, GS_ERR_INPUT, path, 0, key, "cannot open: %s", strerror(errno));
        return NULL;
    }
    struct stat st;
    const char *kind = fstat(fd, &st) == 0 ? kind_of(st.st_mode) : "unreadable";
    if (kind) {
        close(fd);
        gs_error_set(err, GS_ERR_INPUT, path, 0, key, "cannot read %s: give a regular file", kind);
        return NULL;
    }
    if (st.st_size > GS_DATA_FILE_MAX_BYTES) {
        close(fd);
        gs_error_set(err, GS_ERR_INPUT, path, 0, key, "the file is %lld bytes, over the limit of %ld",
                     (long long)st.st_size, GS_DATA_FILE_MAX_BYTES);
        return NULL;
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "r");
    if (!f) {
        close(fd);
        gs_error_set(err, GS_ERR_INPUT, path, 0, key, "cannot open: %s", strerror(errno));
        return NULL;
    }
    int line = nul_line(f);
    if (line) {
        fclose(f);
        gs_error_set(err, GS_ERR_INPUT, path, line, key, "a NUL byte: this is not a text file");
        return NULL;
    }
    rewind(f);
    return f;
}
