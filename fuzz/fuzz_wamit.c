/* fuzz_wamit: a WAMIT .3 exciting-force file, read and turned into the
 * per-component force table for a small sea (as a run does). */
#include <stdio.h>
#include <string.h>

#include "../sim/rao.h"
#include "../sim/rao_data.h"
#include "../sim/wave_field.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_temp(data, size, ".3");
    if (!path) return 0;
    gs_rao_data d;
    gs_error err = {0};
    if (gs_rao_data_load_wamit(&d, path, 1.0, &err) == 0) {
        static gs_wave_field wf;
        static int have_wf;
        if (!have_wf) {
            gs_sea_desc sea;
            memset(&sea, 0, sizeof sea);
            sea.hs_m = 1;
            sea.peak_frequency_rad_s = 0.8;
            sea.components = 16;
            gs_sea_desc r = gs_sea_desc_resolve(&sea);
            have_wf = gs_wave_field_make(&wf, &r, 1, &err) == 0;
        }
        gs_rao_table t;
        memset(&t, 0, sizeof t);
        if (have_wf && gs_rao_table_make_wamit(&t, &wf, &d, &err) == 0) gs_rao_table_free(&t);
        gs_rao_data_free(&d);
    }
    remove(path);
    return 0;
}
