/* output_nc_table: a table as NetCDF-4 (CF-1.10): one dimension, one
 * variable per column (float64, uint64 or string) with units and
 * long_name, and text or uint64 global attributes. Written for the sweep's
 * results.nc (sweep_results_nc.h); it knows nothing of sweeps. Like
 * umbilical.nc, the same table gives the same bytes (output_netcdf.c says
 * why netCDF-C allows that). */
#ifndef GS_OUTPUT_NC_TABLE_H
#define GS_OUTPUT_NC_TABLE_H

#include <stddef.h>
#include <stdint.h>

#include "../sim/error.h"

typedef enum gs_nc_col_kind { GS_NC_COL_DOUBLE = 0, GS_NC_COL_UINT64, GS_NC_COL_STRING } gs_nc_col_kind;

typedef struct gs_nc_col {
    const char *name;      /* the variable's name (may hold '.', as "sea.hs_m") */
    const char *units;     /* NULL: none (strings) */
    const char *long_name; /* NULL: none */
    gs_nc_col_kind kind;
    const double *d;      /* n values; NaN is missing (_FillValue NaN) */
    const uint64_t *u;    /* n values */
    const char *const *s; /* n strings */
} gs_nc_col;

typedef struct gs_nc_attr {
    const char *name;
    const char *text; /* a text attribute, or NULL for the uint64 below */
    uint64_t u;
} gs_nc_attr;

typedef struct gs_nc_table {
    const char *dim; /* "case" */
    size_t n;        /* rows (>= 1) */
    const gs_nc_col *cols;
    int ncols;
    const gs_nc_attr *attrs; /* global */
    int nattrs;
} gs_nc_table;

/* Writes t to path (replacing it). 0, or -1 with err (GS_ERR_IO); a failed
 * write removes what it made. */
int gs_output_nc_table_write(const char *path, const gs_nc_table *t, gs_error *err);

#endif
