/* sea_detail: tail-of-spectrum slope tiles (see sea_detail.h for why). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../sim/constants.h"
#include "../sim/detmath.h"
#include "../sim/rng.h"
#include "../sim/spectrum.h"
#include "sea_detail.h"

enum { STREAM_DETAIL = 0x5e7a11 }; /* independent of the simulation's streams */
#define COMPONENTS_PER_TILE 48
#define LAMBDA_MIN_M        0.1 /* shortest detail wave; well above capillary lengths (1.7 cm) */
#define SPREAD_S            2.0

static const double TILE_LENGTH_M[GS_DETAIL_TILES] = {23.0, 3.1};

static void tile_free(gs_sea_detail_tile *t)
{
    double *bufs[] = {t->kx, t->ky, t->omega_rad_s, t->amp_m, t->phase_rad, t->row_re, t->row_im, t->col_re, t->col_im};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
    memset(t, 0, sizeof *t);
}

void gs_sea_detail_free(gs_sea_detail *d)
{
    for (int i = 0; i < GS_DETAIL_TILES; i++) tile_free(&d->tile[i]);
    memset(d, 0, sizeof *d);
}

/* cos-2s spreading by rejection (as the wave field draws its directions) */
static double draw_spread(gs_rng *rng)
{
    for (;;) {
        double th = (2.0 * gs_rng_uniform(rng) - 1.0) * GS_PI;
        double c = gs_cos(0.5 * th);
        double p = c > 0.0 ? c * c * c * c : 0.0; /* cos^(2s), s = 2 */
        if (gs_rng_uniform(rng) < p) return th;
    }
}

static int tile_make(gs_sea_detail_tile *t, const gs_wave_field *wf, double mean_dir, double w_lo, double w_hi,
                     double length_m, int n, gs_rng *rng)
{
    int m = COMPONENTS_PER_TILE;
    t->length_m = length_m;
    t->n = n;
    t->omega_lo_rad_s = w_lo;
    t->omega_hi_rad_s = w_hi;
    /* gone by about 30 of its longest waves away */
    t->fade_m = 30.0 * 2.0 * GS_PI * GS_G_M_S2 / (w_lo * w_lo);
    double **comp[] = {&t->kx, &t->ky, &t->omega_rad_s, &t->amp_m, &t->phase_rad};
    for (int i = 0; i < 5; i++)
        if (!(*comp[i] = calloc((size_t)m, sizeof(double)))) return -1;
    double **fac[] = {&t->row_re, &t->row_im, &t->col_re, &t->col_im};
    for (int i = 0; i < 4; i++)
        if (!(*fac[i] = malloc(sizeof(double) * (size_t)m * (size_t)n))) return -1;
    double dk = 2.0 * GS_PI / length_m, dlog = gs_log(w_hi / w_lo) / m;
    int nc = 0;
    for (int b = 0; b < m; b++) {
        /* one frequency at random inside each log-spaced bin */
        double w = w_lo * gs_exp((b + gs_rng_uniform(rng)) * dlog),
               dw = w_lo * (gs_exp((b + 1) * dlog) - gs_exp(b * dlog));
        double k = w * w / GS_G_M_S2;
        /* the nearest lattice point in the drawn direction, not one taken
         * already (two components on one lattice point would interfere) */
        long p = 0, q = 0;
        int found = 0;
        for (int tries = 0; tries < 64 && !found; tries++) {
            double sn, cs;
            gs_sincos(mean_dir + draw_spread(rng), &sn, &cs);
            p = lround(k * cs / dk);
            q = lround(k * sn / dk);
            found = p != 0 || q != 0;
            for (int j = 0; j < nc && found; j++) {
                long pj = lround(t->kx[j] / dk), qj = lround(t->ky[j] / dk);
                if ((pj == p && qj == q) || (pj == -p && qj == -q)) found = 0;
            }
        }
        if (!found) continue;
        t->kx[nc] = (double)p * dk;
        t->ky[nc] = (double)q * dk;
        double ks = sqrt(t->kx[nc] * t->kx[nc] + t->ky[nc] * t->ky[nc]);
        t->omega_rad_s[nc] = sqrt(GS_G_M_S2 * ks); /* deep-water dispersion of the lattice wave */
        /* the bin's variance, carried by the lattice wave */
        t->amp_m[nc] = sqrt(2.0 * gs_jonswap_density(w, wf->hs_target_m, wf->omega_peak_rad_s, wf->gamma) * dw);
        t->phase_rad[nc] = 2.0 * GS_PI * gs_rng_uniform(rng);
        nc++;
    }
    t->ncomp = nc;
    /* lattice factors e^{-i k x}, x = node * L / n: exactly periodic */
    double *arg = malloc(sizeof(double) * 3 * (size_t)nc + 1);
    if (!arg) return -1;
    double *s = arg + nc, *c = s + nc;
    for (int node = 0; node < n; node++) {
        double x = length_m * node / n;
        for (int axis = 0; axis < 2; axis++) {
            const double *k = axis ? t->ky : t->kx;
            double *re = (axis ? t->col_re : t->row_re) + (size_t)node * (size_t)nc;
            double *im = (axis ? t->col_im : t->row_im) + (size_t)node * (size_t)nc;
            for (int i = 0; i < nc; i++) arg[i] = -k[i] * x;
            gs_sincos_batch(nc, arg, s, c);
            memcpy(re, c, sizeof(double) * (size_t)nc);
            memcpy(im, s, sizeof(double) * (size_t)nc);
        }
    }
    free(arg);
    return 0;
}

int gs_sea_detail_make(gs_sea_detail *d, const gs_wave_field *wf, uint64_t seed, int texels)
{
    memset(d, 0, sizeof *d);
    if (wf->n == 0 || wf->hs_target_m <= 0.0) return 0;
    int n = texels > 0 ? texels : 128;
    double w_lo = 0.0, sx = 0.0, sy = 0.0;
    for (int i = 0; i < wf->n; i++) {
        if (wf->omega_rad_s[i] > w_lo) w_lo = wf->omega_rad_s[i];
        double e = wf->amp_m[i] * wf->amp_m[i];
        sx += e * gs_cos(wf->dir_rad[i]);
        sy += e * gs_sin(wf->dir_rad[i]);
    }
    double w_hi = sqrt(GS_G_M_S2 * 2.0 * GS_PI / LAMBDA_MIN_M);
    if (w_lo >= w_hi) return 0;
    d->omega_lo_rad_s = w_lo;
    d->omega_hi_rad_s = w_hi;
    d->mean_dir_rad = gs_atan2(sy, sx);
    gs_rng rng;
    gs_rng_seed(&rng, seed, STREAM_DETAIL);
    double w_mid = sqrt(w_lo * w_hi);
    double band[GS_DETAIL_TILES + 1] = {w_lo, w_mid, w_hi};
    for (int i = 0; i < GS_DETAIL_TILES; i++)
        if (tile_make(&d->tile[i], wf, d->mean_dir_rad, band[i], band[i + 1], TILE_LENGTH_M[i], n, &rng) != 0) {
            gs_sea_detail_free(d);
            return -1;
        }
    d->ntiles = GS_DETAIL_TILES;
    return 0;
}

void gs_sea_detail_slopes(const gs_sea_detail *d, int ti, double t_s, float *out)
{
    const gs_sea_detail_tile *t = &d->tile[ti];
    int nc = t->ncomp, n = t->n;
    /* A = a e^{i (w t + eps)}; per row B = A e^{-i kx x}; slopes are
     * sum k Im(B e^{-i ky y}) (d/dx of a cos(phi) is a kx sin(phi)) */
    double buf[6 * COMPONENTS_PER_TILE] = {0}, ar[COMPONENTS_PER_TILE] = {0}, ai[COMPONENTS_PER_TILE] = {0};
    for (int i = 0; i < nc; i++) buf[i] = t->omega_rad_s[i] * t_s + t->phase_rad[i];
    gs_sincos_batch(nc, buf, ai, ar);
    for (int i = 0; i < nc; i++) ar[i] *= t->amp_m[i], ai[i] *= t->amp_m[i];
    double *bnr = buf, *bni = bnr + nc, *ber = bni + nc, *bei = ber + nc;
    for (int row = 0; row < n; row++) {
        const double *rr = t->row_re + (size_t)row * (size_t)nc, *ri = t->row_im + (size_t)row * (size_t)nc;
        for (int i = 0; i < nc; i++) {
            double br = ar[i] * rr[i] - ai[i] * ri[i], bi = ar[i] * ri[i] + ai[i] * rr[i];
            bnr[i] = br * t->kx[i], bni[i] = bi * t->kx[i];
            ber[i] = br * t->ky[i], bei[i] = bi * t->ky[i];
        }
        for (int col = 0; col < n; col++) {
            const double *cr = t->col_re + (size_t)col * (size_t)nc, *ci = t->col_im + (size_t)col * (size_t)nc;
            double sn = 0.0, se = 0.0;
            for (int i = 0; i < nc; i++) {
                sn += bnr[i] * ci[i] + bni[i] * cr[i];
                se += ber[i] * ci[i] + bei[i] * cr[i];
            }
            float *o = out + 2 * ((size_t)row * (size_t)n + (size_t)col);
            o[0] = (float)se;
            o[1] = (float)sn;
        }
    }
}

double gs_sea_detail_theory_mss(const gs_wave_field *wf, double w_lo, double w_hi)
{
    /* Simpson's rule in ln(omega) (the integrand k^2 S ~ 1/omega is smooth there) */
    int m = 2000;
    double a = gs_log(w_lo), h = (gs_log(w_hi) - a) / m, sum = 0.0;
    for (int i = 0; i <= m; i++) {
        double w = gs_exp(a + i * h), k = w * w / GS_G_M_S2;
        double f = k * k * gs_jonswap_density(w, wf->hs_target_m, wf->omega_peak_rad_s, wf->gamma) * w;
        sum += f * (i == 0 || i == m ? 1.0 : i % 2 ? 4.0 : 2.0);
    }
    return sum * h / 3.0;
}
