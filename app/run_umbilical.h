/* run_umbilical: the cable's part of a finished run — umbilical.nc in the
 * run folder's staging area, and the inspection (analysis/) that goes into
 * summary.json's umbilical block, with the scene's fatigue settings. */
#ifndef GS_RUN_UMBILICAL_H
#define GS_RUN_UMBILICAL_H

#include "../analysis/umbilical_summary.h"
#include "../scene/scene.h"
#include "../sim/error.h"
#include "output_netcdf.h"

/* The analysis settings a scene asks for (fatigue: section; EI). */
gs_umbilical_settings gs_run_umbilical_settings(const gs_scene *sc);

/* The NetCDF writers of glidesim-netcdf.so (module.h), loaded once; NULL
 * after a message on stderr starting with who and saying what needs them
 * ("results.nc is written by"). */
const gs_netcdf_api *gs_netcdf_api_open(const char *who, const char *what);

/* Whether a run of sc writes umbilical.nc: output.umbilical_nc `always`, or
 * `auto` (the default) when the cable is the lumped-mass model, whose
 * along-line state only that file holds; the paper's spring has two end
 * points, already in timeseries.csv (docs/umbilical.md). `never`: no. */
int gs_run_umbilical_writes_nc(const gs_scene *sc);

/* Loads the umbilical.nc writer (glidesim-netcdf.so, module.h) now, so a
 * run finds it missing before simulating: 0, or -1 after a message on
 * stderr starting with who ("run") that names the module to install. */
int gs_run_umbilical_load(const char *who);

/* When cable holds a record (n_nodes >= 2): fills u (free it with
 * gs_umbilical_summary_free) and, when gs_run_umbilical_writes_nc, writes
 * the record to nc_path (a run folder's umbilical.nc, in its staging
 * area); otherwise u is zero (n_nodes 0) and nothing is written. 0, or -1 with err (the netcdf module missing: after a
 * message on stderr). */
int gs_run_umbilical_write(const char *nc_path, const gs_scene *sc, const gs_cable_record *cable,
                           gs_umbilical_summary *u, gs_error *err);

#endif
