/* output_netcdf: DIR/umbilical.nc, the cable record as NetCDF-4 (CF-1.10)
 * for xarray, MATLAB and ncdump: the variables of umbilical_nc_vars.h, and
 * global attributes with the seed, the glidesim version and the resolved
 * scene. The same record and scene give the same bytes (docs/scenes.md
 * says what was done for that). */
#ifndef GS_OUTPUT_NETCDF_H
#define GS_OUTPUT_NETCDF_H

#include <stdint.h>

#include "../sim/cable_record.h"
#include "../sim/error.h"
#include "output_nc_table.h"

typedef struct gs_netcdf_meta {
    uint64_t seed;
    const char *scene_json; /* the resolved scene; NULL -> "" */
    const char *scene_name; /* for the title; NULL -> "" */
    const char *model;      /* the umbilical model's name, e.g. "spring"; NULL -> "" */
} gs_netcdf_meta;

/* Writes r to path (replacing it). 0, or -1 with err (GS_ERR_IO); a failed
 * write removes what it made. */
int gs_output_netcdf_write(const char *path, const gs_cable_record *r, const gs_netcdf_meta *meta, gs_error *err);

/* What glidesim-netcdf.so offers (its gs_module's api; module.h): the
 * writers live there so that only a command writing NetCDF maps netCDF-C
 * and HDF5. A change to this table's shape is a change of GS_MODULE_ABI. */
typedef struct gs_netcdf_api {
    int (*write)(const char *path, const gs_cable_record *r, const gs_netcdf_meta *meta, gs_error *err);
    /* a table with one dimension (output_nc_table.h): the sweep's results.nc */
    int (*write_table)(const char *path, const gs_nc_table *t, gs_error *err);
} gs_netcdf_api;

#endif
