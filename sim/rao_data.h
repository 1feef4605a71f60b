/* rao_data: first-order wave exciting-force coefficients read from a WAMIT
 * ".3" file (PER BETA I Mod Pha Re Im; Capytaine writes the same layout).
 * Kept as the file says (WAMIT axes: z up, heading counter-clockwise from +x,
 * e^{+i w t}); rao.c converts to glidesim's z-down axes when it builds the
 * per-component table. See physics notes (d) and docs/model.md. */
#ifndef GS_RAO_DATA_H
#define GS_RAO_DATA_H

#include "error.h"

typedef struct gs_rao_data {
    int n; /* records */
    double *period_s;
    double *heading_deg; /* WAMIT BETA */
    int *mode;           /* 1..6 */
    double *re, *im;     /* nondimensional: force / (rho g A L^m) */
    double ulen_m;       /* WAMIT length scale; 1 unless told */
    char path[512];
} gs_rao_data;

/* Reads a .3 file. Bad lines are reported with file and line; exit 2 material. */
int gs_rao_data_load_wamit(gs_rao_data *d, const char *path, double ulen_m, gs_error *err);
void gs_rao_data_free(gs_rao_data *d);

#endif
