/* fuzz_scene: a scene file, loaded as `glidesim run` loads it (YAML tree,
 * key table, cross-key rules, the vehicle file, the sim's own checks). */
#include <stdio.h>

#include "../scene/scene.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_temp(data, size, ".yaml");
    if (!path) return 0;
    gs_scene sc;
    gs_error err = {0};
    if (gs_scene_load(&sc, path, NULL, 0, &err) == 0) gs_scene_free(&sc);
    remove(path);
    return 0;
}
