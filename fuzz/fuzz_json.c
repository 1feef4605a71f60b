/* fuzz_json: JSON as `glidesim plot` reads summary.json. */
#include "../plot/json_read.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    gs_json v;
    gs_error err = {0};
    if (gs_json_parse((const char *)data, size, "fuzz.json", &v, &err) == 0) {
        (void)gs_json_get_number(&v, "samples", 0);
        gs_json_free(&v);
    }
    return 0;
}
