/* data_dir: the run-time location of the shipped files; see data_dir.h. */
#define _DEFAULT_SOURCE
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "data_dir.h"

/* Set by CMake: the source and build folders of this build, and the
 * installed data folder relative to the installed executable's folder. */
#ifndef GLIDESIM_SOURCE_DIR
#define GLIDESIM_SOURCE_DIR ""
#endif
#ifndef GLIDESIM_BUILD_DIR
#define GLIDESIM_BUILD_DIR ""
#endif
#ifndef GLIDESIM_DATA_REL
#define GLIDESIM_DATA_REL "../share/glidesim"
#endif

int gs_exe_dir(char *out, size_t size)
{
    char exe[PATH_MAX];
    out[0] = '\0';
    if (!realpath("/proc/self/exe", exe)) return -1;
    char *slash = strrchr(exe, '/');
    if (!slash) return -1;
    *slash = '\0';
    if ((size_t)snprintf(out, size, "%s", exe[0] ? exe : "/") >= size) {
        out[0] = '\0';
        return -1;
    }
    return 0;
}

int gs_running_from_build_dir(void)
{
    char exe_dir[PATH_MAX], build_dir[PATH_MAX];
    if (!GLIDESIM_BUILD_DIR[0] || gs_exe_dir(exe_dir, sizeof exe_dir)) return 0;
    if (!realpath(GLIDESIM_BUILD_DIR, build_dir)) return 0;
    return !strcmp(exe_dir, build_dir);
}

static int exists(const char *path)
{
    struct stat st;
    return path[0] && stat(path, &st) == 0;
}

int gs_data_dir(char *out, size_t size)
{
    const char *env = getenv("GLIDESIM_DATA_DIR");
    if (env && env[0]) {
        snprintf(out, size, "%s", env);
    } else if (gs_running_from_build_dir()) {
        snprintf(out, size, "%s", GLIDESIM_SOURCE_DIR);
    } else {
        char exe_dir[PATH_MAX];
        if (gs_exe_dir(exe_dir, sizeof exe_dir)) {
            out[0] = '\0';
            return -1;
        }
        char rel[PATH_MAX + 64], abs[PATH_MAX];
        snprintf(rel, sizeof rel, "%s/%s", exe_dir, GLIDESIM_DATA_REL);
        /* /usr/share/glidesim rather than /usr/bin/../share/glidesim in
         * messages and in the resolved scene */
        snprintf(out, size, "%s", realpath(rel, abs) ? abs : rel);
    }
    return exists(out) ? 0 : -1;
}

int gs_data_path(char *out, size_t size, const char *rel)
{
    char dir[PATH_MAX];
    gs_data_dir(dir, sizeof dir);
    if (!dir[0]) {
        out[0] = '\0';
        return -1;
    }
    if ((size_t)snprintf(out, size, "%s/%s", dir, rel) >= size) return -1;
    return exists(out) ? 0 : -1;
}
