/* fuzz_baseline: a golden case's baseline.json as `glidesim golden` reads it. */
#include <stdio.h>

#include "../app/golden_baseline.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_temp(data, size, ".json");
    if (!path) return 0;
    gs_golden_baseline b;
    gs_error err = {0};
    gs_golden_baseline_load(&b, path, &err);
    remove(path);
    return 0;
}
