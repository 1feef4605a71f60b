/* sweep_results_nc: DIR/results.nc, results.csv as NetCDF-4 (CF-1.10) for
 * xarray and MATLAB: dimension `case`, one variable per results.csv column
 * under the same name, with units and long_name, and global attributes
 * with the glidesim version, the sweep file's text and the sweep as
 * resolved. Built from the same outcomes as results.csv, so it is as
 * independent of -j, shards and resuming; written by the netcdf module. */
#ifndef GS_SWEEP_RESULTS_NC_H
#define GS_SWEEP_RESULTS_NC_H

#include "../sweep/sweep_results.h"
#include "output_netcdf.h"

/* The units a varied key's name gives (its suffix: "_m" -> "m", "_deg" ->
 * "degree", "_m_s" -> "m s-1" ...), or NULL when it says none. */
const char *gs_sweep_key_units(const char *key);

/* Writes DIR/results.nc atomically through nc (gs_netcdf_api_open). 0, or
 * -1 with err. */
int gs_sweep_results_nc_write(const char *dir, const gs_sweep *sw, const gs_sweep_cases *c, const gs_sweep_outcomes *o,
                              const gs_netcdf_api *nc, gs_error *err);

#endif
