/* run_umbilical: see run_umbilical.h. */
#define _POSIX_C_SOURCE 200809L
#include "run_umbilical.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "module.h"
#include "output_netcdf.h"

gs_umbilical_settings gs_run_umbilical_settings(const gs_scene *sc)
{
    gs_umbilical_settings s;
    memset(&s, 0, sizeof s);
    s.tn.m = sc->fatigue.tn_m;
    s.tn.k = sc->fatigue.tn_k; /* NaN: from the run */
    s.tn.break_load_n = sc->fatigue.break_load_n;
    s.bending_stiffness_n_m2 = sc->sim.vehicle.umbilical.bending_stiffness_n_m2;
    return s;
}

const gs_netcdf_api *gs_netcdf_api_open(const char *who, const char *what)
{
    const gs_module *m = gs_module_open("netcdf", who, what);
    if (m && !m->api)
        fprintf(stderr,
                "glidesim: %s: the netcdf module has no writer: reinstall the program and its modules together\n", who);
    return m ? m->api : NULL;
}

/* The writer, from the netcdf module; NULL after the loader's message. */
static const gs_netcdf_api *netcdf_api(const char *who)
{
    return gs_netcdf_api_open(who, "umbilical.nc is written by");
}

int gs_run_umbilical_load(const char *who) { return netcdf_api(who) ? 0 : -1; }

int gs_run_umbilical_writes_nc(const gs_scene *sc)
{
    switch (sc->output.umbilical_nc) {
        case GS_UMBILICAL_NC_ALWAYS:
            return 1;
        case GS_UMBILICAL_NC_NEVER:
            return 0;
        default:
            return sc->sim.vehicle.umbilical.model != GS_UMBILICAL_SPRING;
    }
}

int gs_run_umbilical_write(const char *nc_path, const gs_scene *sc, const gs_cable_record *cable,
                           gs_umbilical_summary *u, gs_error *err)
{
    memset(u, 0, sizeof *u);
    if (cable->n_nodes < 2) return 0;
    const gs_netcdf_api *nc = NULL;
    if (gs_run_umbilical_writes_nc(sc) && !(nc = netcdf_api("umbilical.nc")))
        return gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "the netcdf module is not available");
    gs_umbilical_settings s = gs_run_umbilical_settings(sc);
    if (gs_umbilical_summarise(cable, &s, u))
        return gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "out of memory analysing the umbilical");
    if (!nc) return 0;
    /* the resolved scene, as summary.json has it */
    char *json = NULL;
    size_t len = 0;
    FILE *mf = open_memstream(&json, &len);
    if (!mf) {
        gs_umbilical_summary_free(u);
        return gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "out of memory");
    }
    gs_scene_write_json(sc, mf, 0);
    fclose(mf);
    gs_netcdf_meta meta = {sc->sim.seed, json, sc->name,
                           sc->sim.vehicle.umbilical.model == GS_UMBILICAL_SPRING ? "spring" : "lumped"};
    int rc = nc->write(nc_path, cable, &meta, err);
    free(json);
    if (rc) gs_umbilical_summary_free(u);
    return rc;
}
