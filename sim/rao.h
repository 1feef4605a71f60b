/* rao: first-order wave exciting forces on the surface float, as a complex
 * transfer function H_m(omega_i, beta) per wave component i and mode m
 * (surge, sway, heave, yaw; glidesim's z-down body axes; N or N m per metre
 * of wave amplitude), tabulated over the relative heading beta (direction of
 * travel minus the float heading, clockwise) at the components' own
 * frequencies. The load is
 *   F_m(t) = sum_i a_i Re{H_m(omega_i, beta_i) e^{i phi_i}},
 * phi_i the component's phase at the float's actual position, so the
 * encounter frequency comes out of the motion itself. */
#ifndef GS_RAO_H
#define GS_RAO_H

#include "error.h"
#include "rao_data.h"
#include "vehicle.h"
#include "wave_field.h"

enum { GS_MODE_SURGE = 0, GS_MODE_SWAY, GS_MODE_HEAVE, GS_MODE_YAW, GS_MODES };

typedef struct gs_rao_table {
    int n_comp;
    int n_head; /* headings 0, d, 2d, ... (2 pi excluded) */
    double d_head_rad;
    double *re, *im;   /* a_i H: [head][mode][comp], scaled by the amplitude */
    int one_direction; /* every component travels the same way */
    /* Box tables fill a heading row when it is first read (through the
     * functions below): a run visits a few of the 180 rows, and building all
     * of them was most of a short run's time. The values are those of the
     * whole table built at once, bit for bit. NULL: every row is filled. A
     * table belongs to one simulation (rows are filled without locks). */
    unsigned char *row_ready; /* [head] */
    const gs_wave_field *wf;  /* the components (box tables) */
    gs_vehicle vehicle;
    int diffraction;
} gs_rao_table;

/* The built-in closed-form Froude-Krylov box (L x B x static draft) with the
 * long-wave diffraction correction (physics notes (b)); diffraction = 0
 * leaves pure Froude-Krylov. */
int gs_rao_table_make_box(gs_rao_table *t, const gs_wave_field *wf, const gs_vehicle *v, int diffraction,
                          gs_error *err);
/* From WAMIT .3 data (converted to z-down axes; see rao_data.h). */
int gs_rao_table_make_wamit(gs_rao_table *t, const gs_wave_field *wf, const gs_rao_data *d, gs_error *err);
void gs_rao_table_free(gs_rao_table *t);

/* The closed-form box transfer functions at one frequency and heading (the
 * test and the table builder share it). h[m] = re + i im. */
void gs_rao_box(double omega, double beta, const gs_vehicle *v, int diffraction, double re[GS_MODES],
                double im[GS_MODES]);

/* Forces (body axes) for float heading psi, given cos/sin of the phases at
 * the float. */
void gs_rao_forces(const gs_rao_table *t, const gs_wave_field *wf, double psi_rad, const double *cos_phi,
                   const double *sin_phi, double f[GS_MODES]);

/* Table row access for fused sums (float_waves.c): the rows bracketing a
 * relative heading, and pointers to one row's a_i H values. */
void gs_rao_head_weights(const gs_rao_table *t, double beta_rad, int *h0, int *h1, double *w1);
const double *gs_rao_row_re(const gs_rao_table *t, int head, int mode);
const double *gs_rao_row_im(const gs_rao_table *t, int head, int mode);

#endif
