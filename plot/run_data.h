/* run_data: one run folder written by `glidesim run` (timeseries.csv and
 * summary.json) read back for plotting. Columns are found by name, so extra
 * columns are fine; the 21 base columns must all be there. */
#ifndef GS_RUN_DATA_H
#define GS_RUN_DATA_H

#include <stddef.h>

#include "error.h"
#include "json_read.h"

typedef enum gs_run_col {
    GS_COL_T = 0,
    GS_COL_SF_NORTH,
    GS_COL_SF_EAST,
    GS_COL_SF_DOWN,
    GS_COL_SF_HEADING,
    GS_COL_SF_U,
    GS_COL_SF_V,
    GS_COL_SF_W,
    GS_COL_SF_R,
    GS_COL_SG_NORTH,
    GS_COL_SG_EAST,
    GS_COL_SG_DOWN,
    GS_COL_SG_HEADING,
    GS_COL_SG_U,
    GS_COL_SG_V,
    GS_COL_SG_W,
    GS_COL_SG_R,
    GS_COL_RUDDER,
    GS_COL_FOIL_PITCH,
    GS_COL_TENSION,
    GS_COL_WAVE_SF,
    GS_COL_BASE_COUNT, /* the columns above are required */
    GS_COL_FOIL_AOA = GS_COL_BASE_COUNT,
    GS_COL_FOIL_THRUST,
    GS_COL_WAVE_REF,
    GS_COL_HEADING_TARGET,
    GS_COL_COUNT
} gs_run_col;

/* CSV header name of a column. */
const char *gs_run_col_name(gs_run_col c);

typedef struct gs_run_data {
    char dir[512];
    char name[128];            /* last path component of dir: the default label */
    size_t n;                  /* rows */
    double *col[GS_COL_COUNT]; /* n values each; NaN for an optional column that is absent */
    int has_col[GS_COL_COUNT];
    int has_heading_target;        /* some finite heading_target_deg */
    gs_json summary;               /* summary.json as parsed */
    double sf_mae_deg, sg_mae_deg; /* from summary.json "heading", NaN if absent */
    /* the along-cable record (umbilical.nc), set by the caller for the
     * umbilical figures; NULL otherwise. Not owned. */
    const struct gs_cable_record *cable;
} gs_run_data;

/* Reads dir/timeseries.csv and dir/summary.json. On error returns -1 with
 * err naming the file and (for the CSV) the line. */
int gs_run_data_load(gs_run_data *run, const char *dir, gs_error *err);
/* Parses CSV text (file is only used in messages). */
int gs_run_data_parse_csv(gs_run_data *run, const char *text, size_t len, const char *file, gs_error *err);
/* A run still in memory (the renderer's record) as run data, converted as
 * timeseries.csv does (degrees, deg/s); no summary, so the MAE fields are
 * NaN. Needs at least one sample. */
struct gs_record;
int gs_run_data_from_record(gs_run_data *run, const struct gs_record *rec, const char *name, gs_error *err);
void gs_run_data_free(gs_run_data *run);

#endif
