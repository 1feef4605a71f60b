/* drift: second-order (drift) wave forces on the surface float. Built-in
 * coefficients D_i(omega, beta) = F_mean / a^2 from the short-wave wall
 * asymptote of the box (1/2 rho g per unit length of illuminated side,
 * weighted by the squared direction cosine) times a reflection factor
 * R^2 = (kB)^2 / (1 + (kB)^2) that vanishes in long waves (physics notes
 * (c); a documented choice in docs/model.md). Mean drift is sum a_i^2 D_i;
 * the slowly varying force uses Newman's approximation without its
 * sum-frequency part: F = |sum a_i sqrt(D_i) e^{i phi_i}|^2 per sign class. */
#ifndef GS_DRIFT_H
#define GS_DRIFT_H

#include "vehicle.h"
#include "wave_field.h"

typedef struct gs_drift {
    int n;
    /* per component, with c_x = 1/2 rho g R^2 B and c_y = 1/2 rho g R^2 L: */
    double *cos_dir, *sin_dir; /* of the travel direction */
    double *mean_x, *mean_y;   /* a^2 c */
    double *root_x, *root_y;   /* a sqrt(c) */
    double *dcos_x, *dcos_y;   /* scratch: direction cosines at the current heading */
    int one_direction;         /* long-crested: the fast path of gs_drift_forces */
    double sum_mean_x, sum_mean_y, ratio_y_x;
} gs_drift;

int gs_drift_make(gs_drift *d, const gs_wave_field *wf, const gs_vehicle *v);
void gs_drift_free(gs_drift *d);

/* Surge and sway drift (body axes) at float heading psi. mean_only = 1 gives
 * the constant mean drift; else the slowly varying Newman force. */
void gs_drift_forces(gs_drift *d, const gs_wave_field *wf, double psi_rad, const double *cos_phi, const double *sin_phi,
                     int mean_only, double *fx_n, double *fy_n);

/* The long-crested case given |sum_i root_x,i e^{i phi_i}|^2 (float_waves.c
 * computes that sum in its fused pass). */
void gs_drift_one_direction(const gs_drift *d, double psi_rad, int mean_only, double abs2_root_sum, double *fx_n,
                            double *fy_n);

#endif
