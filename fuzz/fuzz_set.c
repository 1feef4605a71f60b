/* fuzz_set: --set overrides: every line of the input is one key.path=value
 * grafted onto a minimal scene, as the command line does. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../scene/scene.h"
#include "fuzz_util.h"

#define MAX_SETS 8

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char base[] = "sim:\n  duration_s: 1\n";
    const char *path = fuzz_write_temp((const uint8_t *)base, sizeof base - 1, ".yaml");
    if (!path) return 0;
    char *text = fuzz_cstr(data, size);
    const char *sets[MAX_SETS];
    int n = 0;
    for (char *p = text; p && n < MAX_SETS;) {
        char *nl = strchr(p, '\n');
        if (nl) *nl = '\0';
        sets[n++] = p;
        p = nl ? nl + 1 : NULL;
    }
    gs_scene sc;
    gs_error err = {0};
    if (gs_scene_load(&sc, path, sets, n, &err) == 0) gs_scene_free(&sc);
    free(text);
    remove(path);
    return 0;
}
