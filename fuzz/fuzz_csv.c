/* fuzz_csv: a run's timeseries.csv as `glidesim plot` reads it. */
#include <string.h>

#include "../plot/run_data.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    gs_run_data run;
    memset(&run, 0, sizeof run);
    gs_error err = {0};
    /* Like gs_run_data_load: the caller frees whether or not parsing succeeded. */
    gs_run_data_parse_csv(&run, (const char *)data, size, "fuzz.csv", &err);
    gs_run_data_free(&run);
    return 0;
}
