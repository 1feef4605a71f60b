/* scene_test_util: see scene_test_util.h. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "scene_test_util.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

const char *scene_test_write_file(const char *file_name, const char *text)
{
    static char path[1024];
    char dir[900];
    snprintf(dir, sizeof dir, "%s/scene_tests", GS_TEST_BINARY_DIR);
    mkdir(dir, 0777);
    snprintf(path, sizeof path, "%s/%s", dir, file_name);
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        abort();
    }
    fputs(text, f);
    fclose(f);
    return path;
}

const char *scene_test_write(const char *name, const char *text)
{
    char file_name[300];
    snprintf(file_name, sizeof file_name, "%s.yaml", name);
    return scene_test_write_file(file_name, text);
}

const char *scene_test_dir_real(void)
{
    static char real[PATH_MAX];
    char dir[900];
    snprintf(dir, sizeof dir, "%s/scene_tests", GS_TEST_BINARY_DIR);
    mkdir(dir, 0777);
    if (!realpath(dir, real)) {
        perror(dir);
        abort();
    }
    return real;
}

int scene_test_load(gs_scene *sc, const char *name, const char *text, const char *const *sets, int nsets, gs_error *err)
{
    const char *path = scene_test_write(name, text);
    memset(err, 0, sizeof *err);
    return gs_scene_load(sc, path, sets, nsets, err);
}
