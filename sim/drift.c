/* drift: the second-order force model; see drift.h. */
#include "drift.h"

#include <math.h>
#include <stdlib.h>

#include "constants.h"
#include "detmath.h"

int gs_drift_make(gs_drift *d, const gs_wave_field *wf, const gs_vehicle *v)
{
    d->n = wf->n;
    d->c_x = calloc((size_t)(wf->n > 0 ? wf->n : 1), sizeof(double));
    d->c_y = calloc((size_t)(wf->n > 0 ? wf->n : 1), sizeof(double));
    d->dcos_x = calloc((size_t)(wf->n > 0 ? wf->n : 1), sizeof(double));
    d->dcos_y = calloc((size_t)(wf->n > 0 ? wf->n : 1), sizeof(double));
    if (!d->c_x || !d->c_y || !d->dcos_x || !d->dcos_y) {
        gs_drift_free(d);
        return -1;
    }
    double B = v->sf.body.beam_m, L = v->sf.body.length_m;
    for (int i = 0; i < wf->n; i++) {
        double kb = wf->k_rad_m[i] * B;
        double r2 = kb * kb / (1.0 + kb * kb);
        double half_rho_g = 0.5 * GS_RHO_KG_M3 * GS_G_M_S2;
        d->c_x[i] = half_rho_g * r2 * B;
        d->c_y[i] = half_rho_g * r2 * L;
    }
    return 0;
}

void gs_drift_free(gs_drift *d)
{
    free(d->c_x);
    free(d->c_y);
    free(d->dcos_x);
    free(d->dcos_y);
    d->c_x = d->c_y = d->dcos_x = d->dcos_y = NULL;
    d->n = 0;
}

/* One axis: coefficient D_i = c_i * dc_i |dc_i| (dc the direction cosine). */
static double axis_force(int n, const double *amp, const double *c, const double *dcos,
                         const double *cph, const double *sph, int mean_only)
{
    if (mean_only) {
        double f = 0.0;
        for (int i = 0; i < n; i++) f += amp[i] * amp[i] * c[i] * dcos[i] * fabs(dcos[i]);
        return f;
    }
    /* F = |A+|^2 - |A-|^2, A = sum a sqrt(|D|) e^{i phi} over each sign class */
    double pr = 0.0, pi = 0.0, nr = 0.0, ni = 0.0;
    for (int i = 0; i < n; i++) {
        double s = amp[i] * sqrt(c[i]) * fabs(dcos[i]);
        if (dcos[i] >= 0.0) {
            pr += s * cph[i];
            pi += s * sph[i];
        } else {
            nr += s * cph[i];
            ni += s * sph[i];
        }
    }
    return (pr * pr + pi * pi) - (nr * nr + ni * ni);
}

void gs_drift_forces(gs_drift *d, const gs_wave_field *wf, double psi,
                     const double *cph, const double *sph, int mean_only, double *fx, double *fy)
{
    for (int i = 0; i < wf->n; i++) gs_sincos(wf->dir_rad[i] - psi, &d->dcos_y[i], &d->dcos_x[i]);
    *fx = axis_force(wf->n, wf->amp_m, d->c_x, d->dcos_x, cph, sph, mean_only);
    *fy = axis_force(wf->n, wf->amp_m, d->c_y, d->dcos_y, cph, sph, mean_only);
}
