/* fuzz_polar: a foil polar CSV (alpha_deg,cl,cd), read and evaluated. */
#include <stdio.h>

#include "../sim/polar.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_temp(data, size, ".csv");
    if (!path) return 0;
    gs_polar p;
    gs_error err = {0};
    if (gs_polar_load_csv(&p, path, &err) == 0) {
        double cl, cd;
        for (int i = -4; i <= 4; i++) gs_polar_eval(&p, i * 0.9, &cl, &cd);
    }
    remove(path);
    return 0;
}
