/* cable_load: DIR/umbilical.nc read back into a gs_cable_record, for the
 * figures and `glidesim umbilical` (the same struct the simulation fills, so
 * the plots and the analysis see exactly what the run recorded). */
#ifndef GS_CABLE_LOAD_H
#define GS_CABLE_LOAD_H

#include "../sim/cable_record.h"
#include "../sim/error.h"

/* Reads path into r (initialised here; free with gs_cable_record_free).
 * Returns 0, or -1 with err naming the file (kind GS_ERR_INPUT: missing,
 * not NetCDF, or a variable missing or of the wrong shape). */
int gs_cable_load_netcdf(const char *path, gs_cable_record *r, gs_error *err);

/* gs_cable_load_netcdf of DIR/umbilical.nc. */
int gs_cable_load_run(const char *dir, gs_cable_record *r, gs_error *err);

#endif
