/* fuzz_sweep: a sweep file, read as `glidesim sweep` reads it: parsed,
 * expanded into cases, cases.csv written, and, for a sweep of a few cases,
 * every case's scene loaded (so the mapping of a scene error back to the
 * sweep file's line runs too). The origin is a file in scenes/sweeps/, so a
 * base: of the shipped sweeps resolves (the harness runs in the source
 * tree). Expansion is skipped above a few thousand cases only to keep each
 * input fast; the refusal of a sweep over GS_SWEEP_MAX_CASES is still run,
 * since it allocates nothing. */
#include <stdlib.h>

#include "../sweep/sweep.h"
#include "fuzz_util.h"

#define EXPAND_MAX_CASES 4096
#define CHECK_MAX_CASES  3

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    gs_sweep sw;
    gs_error err = {0};
    if (gs_sweep_parse(&sw, (const char *)data, size, "scenes/sweeps/fuzz.yaml", &err)) return 0;
    double n = sw.nseeds; /* in double: the product may exceed any integer */
    for (int a = 0; a < sw.naxes; a++) n *= sw.axes[a].npoints;
    if (sw.scatter.present) n *= sw.scatter.nbins;
    if (n <= EXPAND_MAX_CASES || n > GS_SWEEP_MAX_CASES) {
        gs_sweep_cases cases;
        if (gs_sweep_expand(&sw, &cases, &err) == 0) {
            size_t len;
            free(gs_sweep_cases_csv(&cases, &len));
            if (cases.n <= CHECK_MAX_CASES) gs_sweep_check(&sw, &cases, &err);
            gs_sweep_cases_free(&cases);
        }
    }
    gs_sweep_free(&sw);
    return 0;
}
