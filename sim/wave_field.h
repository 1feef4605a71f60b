/* wave_field: the irregular sea as a sum of N linear (Airy, deep-water)
 * components, built once from a JONSWAP spectrum and a seed. It is the only
 * description of the sea in glidesim: the float's wave loads, the glider's
 * orbital velocity, the CSV's elevation column and the renderer's surface
 * mesh all evaluate this object, so what is drawn is what forces the float.
 *
 * Frames: NED. x = north, y = east, z = down (depth below still water).
 * Component i: elevation a_i cos(phi_i), phi_i = omega_i t - kx_i x - ky_i y + eps_i,
 * travelling toward the compass direction dir_i (0 = north, pi/2 = east).
 * Storage is structure-of-arrays so that the sums vectorise. */
#ifndef GS_WAVE_FIELD_H
#define GS_WAVE_FIELD_H

#include <stdint.h>

#include "error.h"

typedef struct gs_sea_desc {
    double hs_m;                 /* significant wave height; 0 = calm water */
    double peak_frequency_rad_s; /* 0: use peak_period_s */
    double peak_period_s;        /* used when peak_frequency_rad_s is 0 */
    double gamma;                /* JONSWAP peak enhancement; 0 -> 3.3 */
    double direction_rad;        /* mean direction the waves travel toward */
    int components;              /* frequency components; 0 -> 128 */
    double omega_max_rad_s;      /* upper end of the discretisation; 0 -> 4 * peak */
    double spreading_s;          /* cos-2s spreading exponent; 0 = long-crested */
} gs_sea_desc;

typedef struct gs_wave_field {
    int n;
    double hs_target_m;
    double omega_peak_rad_s;
    double gamma;
    double d_omega_rad_s; /* bin width */
    double *amp_m;        /* a_i = sqrt(2 S(omega_i) d_omega) (x spreading weight) */
    double *omega_rad_s;
    double *k_rad_m;   /* omega^2 / g */
    double *dir_rad;   /* travel direction of each component */
    double *kx, *ky;   /* k cos(dir), k sin(dir) */
    double *phase_rad; /* eps_i, uniform on [0, 2 pi) */
} gs_wave_field;

/* Fills defaults in desc (zero fields), validates, and builds the field.
 * Returns 0, or -1 with err (key names the sea.* field). */
int gs_wave_field_make(gs_wave_field *wf, const gs_sea_desc *desc, uint64_t seed, gs_error *err);
void gs_wave_field_free(gs_wave_field *wf);
/* The resolved desc (defaults filled), as gs_wave_field_make would use it. */
gs_sea_desc gs_sea_desc_resolve(const gs_sea_desc *desc);

/* Surface elevation (up positive, m) at one point. */
double gs_wave_field_elevation(const gs_wave_field *wf, double x_m, double y_m, double t_s);

/* The surface at many points: elevation and, if the pointers are non-NULL,
 * its slopes d(eta)/dx and d(eta)/dy (for normals). Bit-identical to calling
 * gs_wave_field_elevation point by point. For the renderer's mesh. */
void gs_wave_field_surface_batch(const gs_wave_field *wf, int npts, const double *x_m, const double *y_m, double t_s,
                                 double *eta_m, double *deta_dx, double *deta_dy);

/* Orbital velocity and acceleration (NED, m/s, m/s^2) and dynamic pressure
 * (Pa) at a point z_m below the still-water level (z >= 0; linear theory with
 * e^{-k z} decay, no stretching above z = 0). Any out pointer may be NULL. */
typedef struct gs_wave_kinematics {
    double vel_m_s[3];
    double acc_m_s2[3];
    double pressure_pa;
} gs_wave_kinematics;
void gs_wave_field_kinematics(const gs_wave_field *wf, double x_m, double y_m, double z_m, double t_s,
                              gs_wave_kinematics *out);

/* Phases phi_i at a point, and their cosines/sines: the building block the
 * force sums use (scratch arrays of length wf->n). */
void gs_wave_field_phases(const gs_wave_field *wf, double x_m, double y_m, double t_s, double *cos_phi,
                          double *sin_phi);

/* Spectral moment m_j = sum a_i^2/2 * omega_i^j of the discretised sea. */
double gs_wave_field_moment(const gs_wave_field *wf, int j);

#endif
