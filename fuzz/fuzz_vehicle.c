/* fuzz_vehicle: a vehicle file (float:, glider:, umbilical:) on top of the
 * paper's vehicle, then the sim's check of the result. */
#include <stdio.h>
#include <string.h>

#include "../scene/vehicle_file.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_temp(data, size, ".yaml");
    if (!path) return 0;
    gs_vehicle_values vv;
    memset(&vv, 0, sizeof vv);
    vv.v = gs_vehicle_paper();
    gs_error err = {0};
    if (gs_vehicle_file_load(&vv, path, &err) == 0) gs_vehicle_check(&vv.v, &err);
    remove(path);
    return 0;
}
