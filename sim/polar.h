/* polar: a tabulated lift/drag polar CL(alpha), CD(alpha) of a symmetric
 * section, given for 0..180 deg and mirrored for negative angles
 * (CL odd, CD even). Plain data, no heap: it lives inside gs_vehicle. */
#ifndef GS_POLAR_H
#define GS_POLAR_H

#include "error.h"

#define GS_POLAR_MAX 256

typedef struct gs_polar {
    int n;                          /* 0: no table */
    double alpha_rad[GS_POLAR_MAX]; /* strictly increasing, from 0 to pi */
    double cl[GS_POLAR_MAX];
    double cd[GS_POLAR_MAX];
} gs_polar;

/* Linear interpolation; alpha in radians, any sign, wrapped to (-pi, pi]. */
void gs_polar_eval(const gs_polar *p, double alpha_rad, double *cl, double *cd);

/* Checks the table (monotonic, 0..180 deg, finite). Returns 0 or -1 with err. */
int gs_polar_check(const gs_polar *p, const char *what, gs_error *err);

/* Reads a CSV "alpha_deg,cl,cd" (header line, '#' comments). */
int gs_polar_load_csv(gs_polar *p, const char *path, gs_error *err);

#endif
