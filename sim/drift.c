/* drift: the second-order force model; see drift.h. Everything that does not
 * depend on the float's heading is computed once in gs_drift_make. */
#include "drift.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "detmath.h"

int gs_drift_make(gs_drift *d, const gs_wave_field *wf, const gs_vehicle *v)
{
    memset(d, 0, sizeof *d);
    d->n = wf->n;
    size_t n = (size_t)(wf->n > 0 ? wf->n : 1);
    double **arrs[] = {&d->cos_dir, &d->sin_dir, &d->mean_x, &d->mean_y,
                       &d->root_x,  &d->root_y,  &d->dcos_x, &d->dcos_y};
    for (size_t k = 0; k < sizeof arrs / sizeof arrs[0]; k++)
        if (!(*arrs[k] = calloc(n, sizeof(double)))) {
            gs_drift_free(d);
            return -1;
        }
    double B = v->sf.body.beam_m, L = v->sf.body.length_m;
    double half_rho_g = 0.5 * GS_RHO_KG_M3 * GS_G_M_S2;
    for (int i = 0; i < wf->n; i++) {
        double kb = wf->k_rad_m[i] * B;
        double r2 = kb * kb / (1.0 + kb * kb);
        double cx = half_rho_g * r2 * B, cy = half_rho_g * r2 * L, a = wf->amp_m[i];
        gs_sincos(wf->dir_rad[i], &d->sin_dir[i], &d->cos_dir[i]);
        d->mean_x[i] = a * a * cx;
        d->mean_y[i] = a * a * cy;
        d->root_x[i] = a * sqrt(cx);
        d->root_y[i] = a * sqrt(cy);
        d->sum_mean_x += d->mean_x[i];
        d->sum_mean_y += d->mean_y[i];
    }
    d->ratio_y_x = L / B;
    d->one_direction = 1;
    for (int i = 1; i < wf->n; i++)
        if (wf->dir_rad[i] != wf->dir_rad[0]) d->one_direction = 0;
    return 0;
}

void gs_drift_free(gs_drift *d)
{
    free(d->cos_dir);
    free(d->sin_dir);
    free(d->mean_x);
    free(d->mean_y);
    free(d->root_x);
    free(d->root_y);
    free(d->dcos_x);
    free(d->dcos_y);
    memset(d, 0, sizeof *d);
}

/* One axis with direction cosines dc_i (coefficient D_i = c_i dc_i |dc_i|).
 * Mean: sum a^2 c dc|dc|. Newman: |A+|^2 - |A-|^2 with
 * A+- = sum over dc >= 0 / dc < 0 of a sqrt(c) |dc| e^{i phi}. */
static double axis_force(int n, const double *mean, const double *root, const double *dc, const double *cph,
                         const double *sph, int mean_only)
{
    if (mean_only) {
        double f = 0.0;
        for (int i = 0; i < n; i++) f += mean[i] * dc[i] * fabs(dc[i]);
        return f;
    }
    double pr = 0.0, pi = 0.0, nr = 0.0, ni = 0.0;
    for (int i = 0; i < n; i++) {
        double w = root[i] * fabs(dc[i]);
        double p = dc[i] >= 0.0 ? w : 0.0, q = w - p;
        pr += p * cph[i];
        pi += p * sph[i];
        nr += q * cph[i];
        ni += q * sph[i];
    }
    return (pr * pr + pi * pi) - (nr * nr + ni * ni);
}

/* Long-crested sea: one direction cosine for all components, so each axis is
 * dc|dc| times a heading-free sum, and root_y = root_x sqrt(L/B), so the one
 * sum |sum root_x e^{i phi}|^2 serves both axes. */
void gs_drift_one_direction(const gs_drift *d, double psi, int mean_only, double abs2_root_sum, double *fx, double *fy)
{
    double sp, cp;
    gs_sincos(psi, &sp, &cp);
    double dcx = d->cos_dir[0] * cp + d->sin_dir[0] * sp, dcy = d->sin_dir[0] * cp - d->cos_dir[0] * sp;
    double sx = mean_only ? d->sum_mean_x : abs2_root_sum;
    double sy = mean_only ? d->sum_mean_y : abs2_root_sum * d->ratio_y_x;
    *fx = dcx * fabs(dcx) * sx;
    *fy = dcy * fabs(dcy) * sy;
}

void gs_drift_forces(gs_drift *d, const gs_wave_field *wf, double psi, const double *cph, const double *sph,
                     int mean_only, double *fx, double *fy)
{
    if (d->one_direction) {
        double re = 0.0, im = 0.0;
        for (int i = 0; i < wf->n; i++) {
            re += d->root_x[i] * cph[i];
            im += d->root_x[i] * sph[i];
        }
        gs_drift_one_direction(d, psi, mean_only, re * re + im * im, fx, fy);
        return;
    }
    double sp, cp;
    gs_sincos(psi, &sp, &cp);
    /* cos and sin of (dir_i - psi) by the difference formulas */
    for (int i = 0; i < wf->n; i++) {
        d->dcos_x[i] = d->cos_dir[i] * cp + d->sin_dir[i] * sp;
        d->dcos_y[i] = d->sin_dir[i] * cp - d->cos_dir[i] * sp;
    }
    *fx = axis_force(wf->n, d->mean_x, d->root_x, d->dcos_x, cph, sph, mean_only);
    *fy = axis_force(wf->n, d->mean_y, d->root_y, d->dcos_y, cph, sph, mean_only);
}
