/* sea_detail: the short waves the simulation leaves out, for the picture
 * only. The simulated sea stops at its highest component (by default 4x the
 * peak frequency: waves of 5 m and longer); shorter waves are what tells
 * the eye "water" at the scale of the float. This layer continues the SAME
 * JONSWAP spectrum above the simulated components' highest frequency up to
 * 0.1 m wavelength, as two periodic tiles of slopes (a 23 m tile for the
 * longer part of the tail, a 3.1 m tile for the shorter), drawn from the
 * run's seed once per run: component directions spread cos-2s (s = 2)
 * around the sea's mean direction, wave numbers on the tile's lattice (so
 * the tile is periodic), frequencies from deep-water dispersion
 * omega = sqrt(g |k|) (so the ripples move at their own phase speed), random
 * phases, amplitudes a = sqrt(2 S(omega) d_omega) over log-spaced bins.
 *
 * Each frame the tiles' slopes are evaluated at that instant in double
 * precision on the CPU (separable sums, like sea_mesh) and sampled by the
 * sea shader as a normal perturbation, mip-mapped and faded out with
 * distance. Nothing here moves the float: the detail is too short and too
 * small to force it (and the simulation does not know of it). */
#ifndef GS_SEA_DETAIL_H
#define GS_SEA_DETAIL_H

#include <stdint.h>

#include "../sim/wave_field.h"

#define GS_DETAIL_TILES 2

typedef struct gs_sea_detail_tile {
    double length_m; /* tile side (periodic) */
    double fade_m;   /* distance over which the shader fades it out */
    double omega_lo_rad_s, omega_hi_rad_s;
    int n; /* texels per side */
    int ncomp;
    double *kx, *ky; /* on the lattice 2 pi / L (m, n); north, east */
    double *omega_rad_s, *amp_m, *phase_rad;
    /* time-independent lattice factors e^{-i k x} per row (north) and column
     * (east), node-major */
    double *row_re, *row_im, *col_re, *col_im;
} gs_sea_detail_tile;

typedef struct gs_sea_detail {
    int ntiles;                            /* 0: calm sea or nothing above the simulated band */
    double omega_lo_rad_s, omega_hi_rad_s; /* the whole tail */
    double mean_dir_rad;
    gs_sea_detail_tile tile[GS_DETAIL_TILES];
} gs_sea_detail;

/* texels: per tile side, 0 -> 128. 0 or -1 (out of memory). */
int gs_sea_detail_make(gs_sea_detail *d, const gs_wave_field *wf, uint64_t seed, int texels);
void gs_sea_detail_free(gs_sea_detail *d);
/* Slopes of tile i at time t: 2 floats per texel (d eta/d east, d eta/d
 * north), rows north, columns east (texture order). */
void gs_sea_detail_slopes(const gs_sea_detail *d, int i, double t_s, float *out);
/* Mean-square slope of the tail between omega_lo and omega_hi in theory:
 * integral of k^2 S(omega) d omega with k = omega^2 / g. */
double gs_sea_detail_theory_mss(const gs_wave_field *wf, double omega_lo_rad_s, double omega_hi_rad_s);

#endif
