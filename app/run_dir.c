/* run_dir: see run_dir.h. Linux/POSIX: flock, renameat2, nftw. */
#define _GNU_SOURCE
#include "run_dir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "atomic_file.h"

#define LOCK_NAME   ".glidesim.lock"
#define STAGING_TAG ".glidesim-staging."

struct gs_run_dir {
    char dir[1024];     /* as given, for messages */
    char abs[PATH_MAX]; /* absolute, for the renames */
    char parent[PATH_MAX], base[256];
    char staging[PATH_MAX + 300];
    int lock_fd, staging_lock_fd;
    char command[32];
};

/* The files and folders a run writes itself. Add a line here when a run
 * gains an output file, so that no user-given name can overwrite it. */
static const char *const RESERVED[] = {
    "timeseries.csv",
    "summary.json",
    "timeseries.partial.csv",
    "frames",
    "umbilical.nc",
    "index.html",
    "figures",
    "runs",
    "case.json", /* a sweep case's status (app/sweep_case.c) */
    LOCK_NAME,
    NULL,
};

int gs_run_dir_is_reserved(const char *name)
{
    for (int i = 0; RESERVED[i]; i++)
        if (!strcmp(name, RESERVED[i])) return 1;
    return 0;
}

int gs_run_dir_check_name(const char *name, const char *file, int line, const char *key, gs_error *err)
{
    if (!name[0]) return gs_error_set(err, GS_ERR_INPUT, file, line, key, "empty file name");
    if (strlen(name) > 200) return gs_error_set(err, GS_ERR_INPUT, file, line, key, "file name over 200 bytes");
    if (strchr(name, '/'))
        return gs_error_set(err, GS_ERR_INPUT, file, line, key,
                            "'%s': give a file name inside the output folder, not a path", name);
    if (name[0] == '.')
        return gs_error_set(err, GS_ERR_INPUT, file, line, key, "'%s': a file name may not start with '.'", name);
    for (const unsigned char *p = (const unsigned char *)name; *p; p++)
        if (*p < 0x20 || *p == 0x7f)
            return gs_error_set(err, GS_ERR_INPUT, file, line, key, "file name with a control character");
    if (gs_run_dir_is_reserved(name))
        return gs_error_set(err, GS_ERR_INPUT, file, line, key, "'%s' is one of the run's own files; give another name",
                            name);
    return 0;
}

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)ftw;
    int rc = flag == FTW_DP ? rmdir(path) : unlink(path);
    return rc != 0 && errno != ENOENT ? -1 : 0;
}

int gs_remove_tree(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0) return errno == ENOENT ? 0 : -1;
    if (!S_ISDIR(st.st_mode)) return unlink(path);
    return nftw(path, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

/* Entries an older glidesim (before the lock file) left in a run folder. */
static int looks_like_run_output(const char *name)
{
    size_t n = strlen(name);
    if (gs_run_dir_is_reserved(name)) return 1;
    if (n > 4 && !strcmp(name + n - 4, ".mp4")) return 1;
    return strstr(name, ".tmp") != NULL;
}

/* DIR may be replaced whole only when it is a run folder or empty. */
static int check_replaceable(const gs_run_dir *rd, gs_error *err)
{
    DIR *d = opendir(rd->abs);
    if (!d)
        return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "cannot read the output folder: %s", strerror(errno));
    char foreign[256] = "";
    int marked = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (!strcmp(e->d_name, LOCK_NAME))
            marked = 1;
        else if (!foreign[0] && !looks_like_run_output(e->d_name))
            snprintf(foreign, sizeof foreign, "%s", e->d_name);
    }
    closedir(d);
    if (marked || !foreign[0]) return 0;
    return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "",
                        "the folder holds files glidesim did not write (e.g. '%s'); a run replaces its "
                        "folder as a whole: give a new or empty folder",
                        foreign);
}

static void describe_holder(int fd, char *buf, size_t size)
{
    char txt[300];
    ssize_t n = 0;
    /* the holder writes who it is just after taking the lock: allow it a moment */
    for (int i = 0; i < 50 && (n = pread(fd, txt, sizeof txt - 1, 0)) <= 0; i++) usleep(10000);
    if (n <= 0) {
        snprintf(buf, size, "another glidesim");
        return;
    }
    txt[n] = '\0';
    txt[strcspn(txt, "\n")] = '\0';
    snprintf(buf, size, "%s", txt);
}

static void write_holder(int fd, const char *command)
{
    char host[128] = "?";
    gethostname(host, sizeof host - 1);
    host[sizeof host - 1] = '\0';
    char txt[400];
    int n = snprintf(txt, sizeof txt, "glidesim %s, pid %ld on host %s, since %ld (Unix time)\n", command,
                     (long)getpid(), host, (long)time(NULL));
    if (ftruncate(fd, 0) == 0 && pwrite(fd, txt, (size_t)n, 0) == n) return;
}

/* Opens and flocks path; retries when the file was replaced between open
 * and flock (a commit swapped the folder), so the lock held is always the
 * one at path. */
static int take_lock(const gs_run_dir *rd, const char *path, gs_error *err)
{
    for (int attempt = 0; attempt < 20; attempt++) {
        int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0)
            return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "cannot write in the output folder: %s",
                                strerror(errno));
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            if (e == EWOULDBLOCK) {
                char who[300];
                describe_holder(fd, who, sizeof who);
                close(fd);
                return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "",
                                    "the folder is in use by %s; one run per folder: wait, or give another -o", who);
            }
            close(fd);
            return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "cannot lock the output folder: %s", strerror(e));
        }
        struct stat a, b;
        if (fstat(fd, &a) == 0 && stat(path, &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) return fd;
        close(fd);
    }
    return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "cannot lock the output folder: it keeps changing");
}

/* Staging folders of DIR left by killed processes (the lock is ours, so no
 * live writer owns one). */
static void remove_stale_staging(const gs_run_dir *rd)
{
    DIR *d = opendir(rd->parent);
    if (!d) return;
    char prefix[300];
    snprintf(prefix, sizeof prefix, ".%s" STAGING_TAG, rd->base);
    size_t np = strlen(prefix);
    struct dirent *e;
    while ((e = readdir(d))) {
        if (strncmp(e->d_name, prefix, np) || !e->d_name[np]) continue;
        if (strspn(e->d_name + np, "0123456789") != strlen(e->d_name + np)) continue;
        char path[PATH_MAX + 300];
        snprintf(path, sizeof path, "%s/%s", rd->parent, e->d_name);
        gs_remove_tree(path);
    }
    closedir(d);
}

static int split_path(gs_run_dir *rd, gs_error *err)
{
    if (!realpath(rd->dir, rd->abs))
        return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "cannot resolve the output folder: %s", strerror(errno));
    char *slash = strrchr(rd->abs, '/');
    if (!slash || !slash[1])
        return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "the file system root cannot be a run folder");
    if (strlen(slash + 1) >= sizeof rd->base)
        return gs_error_set(err, GS_ERR_INPUT, rd->dir, 0, "", "folder name too long");
    snprintf(rd->base, sizeof rd->base, "%s", slash + 1);
    if (slash == rd->abs)
        snprintf(rd->parent, sizeof rd->parent, "/");
    else
        snprintf(rd->parent, sizeof rd->parent, "%.*s", (int)(slash - rd->abs), rd->abs);
    return 0;
}

gs_run_dir *gs_run_dir_open(const char *dir, const char *command, gs_error *err)
{
    gs_run_dir *rd = calloc(1, sizeof *rd);
    if (!rd) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        return NULL;
    }
    rd->lock_fd = rd->staging_lock_fd = -1;
    snprintf(rd->dir, sizeof rd->dir, "%s", dir);
    snprintf(rd->command, sizeof rd->command, "%s", command ? command : "");
    char lock[PATH_MAX + 340];
    if (strlen(dir) >= sizeof rd->dir) {
        gs_error_set(err, GS_ERR_INPUT, dir, 0, "", "folder name too long");
        goto fail;
    }
    if (gs_make_dirs(dir, err)) {
        char why[sizeof err->message + sizeof err->file + 8];
        snprintf(why, sizeof why, "%s: %s", err->file, err->message);
        gs_error_set(err, GS_ERR_INPUT, dir, 0, "", "cannot create the output folder (%s)", why);
        goto fail;
    }
    if (split_path(rd, err)) goto fail;
    if (access(rd->abs, W_OK) != 0 || access(rd->parent, W_OK) != 0) {
        gs_error_set(err, GS_ERR_INPUT, dir, 0, "", "output folder (or the folder holding it) not writable: %s",
                     strerror(errno));
        goto fail;
    }
    if (check_replaceable(rd, err)) goto fail;
    snprintf(lock, sizeof lock, "%s/" LOCK_NAME, rd->abs);
    if ((rd->lock_fd = take_lock(rd, lock, err)) < 0) goto fail;
    write_holder(rd->lock_fd, rd->command);
    remove_stale_staging(rd);
    snprintf(rd->staging, sizeof rd->staging, "%s/.%s" STAGING_TAG "%ld", rd->parent, rd->base, (long)getpid());
    if (mkdir(rd->staging, 0777) != 0) {
        gs_error_set(err, GS_ERR_INPUT, dir, 0, "", "cannot create the staging folder %s: %s", rd->staging,
                     strerror(errno));
        rd->staging[0] = '\0';
        goto fail;
    }
    /* the lock that DIR will hold after the swap, held from now on */
    snprintf(lock, sizeof lock, "%s/" LOCK_NAME, rd->staging);
    if ((rd->staging_lock_fd = take_lock(rd, lock, err)) < 0) goto fail;
    write_holder(rd->staging_lock_fd, rd->command);
    return rd;
fail:
    gs_run_dir_abort(rd);
    return NULL;
}

const char *gs_run_dir_path(const gs_run_dir *rd, const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/%s", rd->staging, name);
    return buf;
}

const char *gs_run_dir_final_path(const gs_run_dir *rd, const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/%s", rd->dir, name);
    return buf;
}

const char *gs_run_dir_name(const gs_run_dir *rd) { return rd->dir; }

static void sync_dir(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    fsync(fd);
    close(fd);
}

static void release(gs_run_dir *rd)
{
    if (rd->lock_fd >= 0) close(rd->lock_fd);
    if (rd->staging_lock_fd >= 0) close(rd->staging_lock_fd);
    free(rd);
}

int gs_run_dir_commit(gs_run_dir *rd, gs_error *err)
{
    sync_dir(rd->staging);
    int rc = renameat2(AT_FDCWD, rd->staging, AT_FDCWD, rd->abs, RENAME_EXCHANGE);
    if (rc != 0 && (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP)) {
        /* no atomic exchange here (e.g. NFS): DIR is briefly absent */
        char old[PATH_MAX + 310];
        snprintf(old, sizeof old, "%s.old", rd->staging);
        rc = rename(rd->abs, old);
        if (rc == 0 && (rc = rename(rd->staging, rd->abs)) != 0) {
            int e = errno;
            if (rename(old, rd->abs) != 0) { /* DIR is gone; say where it is */
                gs_error_set(err, GS_ERR_IO, rd->dir, 0, "",
                             "cannot swap the new run in (%s); the earlier one is in %s", strerror(e), old);
                gs_run_dir_abort(rd);
                return -1;
            }
            errno = e;
        }
        if (rc == 0 && strlen(old) < sizeof rd->staging) memcpy(rd->staging, old, strlen(old) + 1);
    }
    if (rc != 0) {
        int e = errno;
        gs_error_set(err, GS_ERR_IO, rd->dir, 0, "", "cannot swap the new run into place: %s", strerror(e));
        gs_run_dir_abort(rd);
        return -1;
    }
    sync_dir(rd->parent);
    /* the staging path now holds the earlier run */
    gs_remove_tree(rd->staging);
    release(rd);
    return 0;
}

void gs_run_dir_abort(gs_run_dir *rd)
{
    if (!rd) return;
    if (rd->staging[0]) gs_remove_tree(rd->staging);
    release(rd);
}
