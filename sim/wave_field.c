/* wave_field: building the components from the spectrum and evaluating the
 * sums; see wave_field.h. Sums run in chunks through scratch arrays so that
 * the phase and sin/cos loops vectorise; every sum adds in the same fixed
 * order (four interleaved partial sums), so results never depend on the
 * compiler's choice of vector width. */
#include "wave_field.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "detmath.h"
#include "rng.h"
#include "spectrum.h"

#define CHUNK 256

/* Independent random streams, so that e.g. switching spreading on does not
 * change the phases. */
enum { STREAM_FREQ = 1, STREAM_PHASE = 2, STREAM_DIR = 3 };

gs_sea_desc gs_sea_desc_resolve(const gs_sea_desc *d)
{
    gs_sea_desc r = *d;
    if (r.peak_frequency_rad_s == 0.0 && r.peak_period_s > 0.0) r.peak_frequency_rad_s = 2.0 * GS_PI / r.peak_period_s;
    if (r.peak_frequency_rad_s == 0.0) r.peak_frequency_rad_s = 1.0;
    r.peak_period_s = 2.0 * GS_PI / r.peak_frequency_rad_s;
    if (r.gamma == 0.0) r.gamma = 3.3;
    if (r.components == 0) r.components = 128;
    if (r.omega_max_rad_s == 0.0) r.omega_max_rad_s = 4.0 * r.peak_frequency_rad_s;
    return r;
}

static int check_desc(const gs_sea_desc *d, gs_error *err)
{
    if (!isfinite(d->hs_m) || d->hs_m < 0.0 || d->hs_m > 20.0)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.hs_m", "must be in [0, 20] m, got %.10g", d->hs_m);
    if (!isfinite(d->peak_frequency_rad_s) || d->peak_frequency_rad_s <= 0.05 || d->peak_frequency_rad_s > 10.0)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.peak_frequency_rad_s",
                            "must be in (0.05, 10] rad/s, got %.10g", d->peak_frequency_rad_s);
    if (!isfinite(d->gamma) || d->gamma < 1.0 || d->gamma > 10.0)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.gamma", "must be in [1, 10], got %.10g", d->gamma);
    if (d->components < 1 || d->components > 4096)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.components", "must be 1..4096, got %d", d->components);
    if (!isfinite(d->omega_max_rad_s) || d->omega_max_rad_s <= d->peak_frequency_rad_s)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.omega_max_rad_s",
                            "must exceed the peak frequency, got %.10g", d->omega_max_rad_s);
    if (!isfinite(d->direction_rad))
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.direction_deg", "must be finite");
    if (!isfinite(d->spreading_s) || d->spreading_s < 0.0 || d->spreading_s > 1000.0)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "sea.spreading_s", "must be in [0, 1000], got %.10g",
                            d->spreading_s);
    return 0;
}

/* A direction offset drawn from the cos-2s density cos^{2s}(theta/2) on
 * (-pi, pi], by rejection against the uniform density (acceptance ~1/sqrt s). */
static double draw_spread(gs_rng *rng, double s)
{
    for (;;) {
        double th = (2.0 * gs_rng_uniform(rng) - 1.0) * GS_PI;
        double c = gs_cos(0.5 * th);
        double p = c > 0.0 ? gs_pow(c, 2.0 * s) : 0.0;
        if (gs_rng_uniform(rng) < p) return th;
    }
}

static int alloc_arrays(gs_wave_field *wf, int n)
{
    double **arrs[] = {&wf->amp_m, &wf->omega_rad_s, &wf->k_rad_m, &wf->dir_rad, &wf->kx, &wf->ky, &wf->phase_rad};
    for (size_t i = 0; i < sizeof arrs / sizeof arrs[0]; i++) {
        *arrs[i] = calloc((size_t)(n > 0 ? n : 1), sizeof(double));
        if (!*arrs[i]) return -1;
    }
    return 0;
}

int gs_wave_field_make(gs_wave_field *wf, const gs_sea_desc *desc_in, uint64_t seed, gs_error *err)
{
    memset(wf, 0, sizeof *wf);
    gs_sea_desc d = gs_sea_desc_resolve(desc_in);
    if (check_desc(&d, err)) return -1;
    int n = d.hs_m > 0.0 ? d.components : 0; /* calm water: no components */
    if (alloc_arrays(wf, n)) {
        gs_wave_field_free(wf);
        return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, "sea.components", "out of memory");
    }
    wf->n = n;
    wf->hs_target_m = d.hs_m;
    wf->omega_peak_rad_s = d.peak_frequency_rad_s;
    wf->gamma = d.gamma;
    wf->d_omega_rad_s = d.omega_max_rad_s / d.components;
    gs_rng rf, rp, rd;
    gs_rng_seed(&rf, seed, STREAM_FREQ);
    gs_rng_seed(&rp, seed, STREAM_PHASE);
    gs_rng_seed(&rd, seed, STREAM_DIR);
    double dw = wf->d_omega_rad_s;
    for (int i = 0; i < n; i++) {
        /* one random frequency inside each bin (MSS waveDirectionalSpectrum) */
        double w = (i + 0.5) * dw + (gs_rng_uniform(&rf) - 0.5) * dw;
        if (w <= 0.0) w = 1e-3 * dw; /* U = 0 exactly in the first bin */
        double dir = d.direction_rad;
        if (d.spreading_s > 0.0) dir += draw_spread(&rd, d.spreading_s);
        double sn, cs;
        gs_sincos(dir, &sn, &cs);
        wf->omega_rad_s[i] = w;
        wf->amp_m[i] = sqrt(2.0 * gs_jonswap_density(w, d.hs_m, d.peak_frequency_rad_s, d.gamma) * dw);
        wf->k_rad_m[i] = w * w / GS_G_M_S2;
        wf->dir_rad[i] = dir;
        wf->kx[i] = wf->k_rad_m[i] * cs;
        wf->ky[i] = wf->k_rad_m[i] * sn;
        wf->phase_rad[i] = 2.0 * GS_PI * gs_rng_uniform(&rp);
    }
    return 0;
}

void gs_wave_field_free(gs_wave_field *wf)
{
    free(wf->amp_m);
    free(wf->omega_rad_s);
    free(wf->k_rad_m);
    free(wf->dir_rad);
    free(wf->kx);
    free(wf->ky);
    free(wf->phase_rad);
    memset(wf, 0, sizeof *wf);
}

/* Fixed-order sum: four interleaved partial sums, then (s0 + s1) + (s2 + s3). */
static double sum4(const double *x, int n)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        s0 += x[i];
        s1 += x[i + 1];
        s2 += x[i + 2];
        s3 += x[i + 3];
    }
    for (; i < n; i++) s0 += x[i];
    return (s0 + s1) + (s2 + s3);
}

static void chunk_phases(const gs_wave_field *wf, int i0, int m, double x, double y, double t, double *phi)
{
    for (int j = 0; j < m; j++) {
        int i = i0 + j;
        phi[j] = wf->omega_rad_s[i] * t - wf->kx[i] * x - wf->ky[i] * y + wf->phase_rad[i];
    }
}

void gs_wave_field_phases(const gs_wave_field *wf, double x, double y, double t, double *cos_phi, double *sin_phi)
{
    double phi[CHUNK];
    for (int i0 = 0; i0 < wf->n; i0 += CHUNK) {
        int m = wf->n - i0 < CHUNK ? wf->n - i0 : CHUNK;
        chunk_phases(wf, i0, m, x, y, t, phi);
        gs_sincos_batch(m, phi, sin_phi ? sin_phi + i0 : NULL, cos_phi ? cos_phi + i0 : NULL);
    }
}

/* Elevation and slopes at one point; chunk sums are added in chunk order. */
static void surface_point(const gs_wave_field *wf, double x, double y, double t, double *eta, double *dx, double *dy)
{
    double phi[CHUNK], s[CHUNK], c[CHUNK], term[CHUNK];
    double e = 0.0, gx = 0.0, gy = 0.0;
    for (int i0 = 0; i0 < wf->n; i0 += CHUNK) {
        int m = wf->n - i0 < CHUNK ? wf->n - i0 : CHUNK;
        chunk_phases(wf, i0, m, x, y, t, phi);
        gs_sincos_batch(m, phi, s, c);
        for (int j = 0; j < m; j++) term[j] = wf->amp_m[i0 + j] * c[j];
        e += sum4(term, m);
        if (dx) {
            /* d/dx of a cos(phi) with dphi/dx = -kx */
            for (int j = 0; j < m; j++) term[j] = wf->amp_m[i0 + j] * wf->kx[i0 + j] * s[j];
            gx += sum4(term, m);
        }
        if (dy) {
            for (int j = 0; j < m; j++) term[j] = wf->amp_m[i0 + j] * wf->ky[i0 + j] * s[j];
            gy += sum4(term, m);
        }
    }
    *eta = e;
    if (dx) *dx = gx;
    if (dy) *dy = gy;
}

double gs_wave_field_elevation(const gs_wave_field *wf, double x, double y, double t)
{
    double e;
    surface_point(wf, x, y, t, &e, NULL, NULL);
    return e;
}

void gs_wave_field_surface_batch(const gs_wave_field *wf, int npts, const double *x, const double *y, double t,
                                 double *eta, double *deta_dx, double *deta_dy)
{
    for (int p = 0; p < npts; p++)
        surface_point(wf, x[p], y[p], t, &eta[p], deta_dx ? &deta_dx[p] : NULL, deta_dy ? &deta_dy[p] : NULL);
}

void gs_wave_field_kinematics(const gs_wave_field *wf, double x, double y, double z, double t, gs_wave_kinematics *out)
{
    double phi[CHUNK], s[CHUNK], c[CHUNK], decay[CHUNK], term[CHUNK];
    double acc[7] = {0};  /* horizontal speed along k-hat split n/e, w, a_n, a_e, a_d, p */
    if (z < 0.0) z = 0.0; /* no stretching above the still-water level */
    for (int i0 = 0; i0 < wf->n; i0 += CHUNK) {
        int m = wf->n - i0 < CHUNK ? wf->n - i0 : CHUNK;
        chunk_phases(wf, i0, m, x, y, t, phi);
        gs_sincos_batch(m, phi, s, c);
        for (int j = 0; j < m; j++) decay[j] = -wf->k_rad_m[i0 + j] * z;
        gs_exp_batch(m, decay, decay);
        const double *a = wf->amp_m + i0, *w = wf->omega_rad_s + i0, *k = wf->k_rad_m + i0;
        const double *kx = wf->kx + i0, *ky = wf->ky + i0;
        /* u = a w e^{-kz} cos(phi) along k-hat; w_down = a w e^{-kz} sin(phi) */
        for (int j = 0; j < m; j++) term[j] = a[j] * w[j] * decay[j] * c[j] * kx[j] / k[j];
        acc[0] += sum4(term, m);
        for (int j = 0; j < m; j++) term[j] = a[j] * w[j] * decay[j] * c[j] * ky[j] / k[j];
        acc[1] += sum4(term, m);
        for (int j = 0; j < m; j++) term[j] = a[j] * w[j] * decay[j] * s[j];
        acc[2] += sum4(term, m);
        for (int j = 0; j < m; j++) term[j] = -a[j] * w[j] * w[j] * decay[j] * s[j] * kx[j] / k[j];
        acc[3] += sum4(term, m);
        for (int j = 0; j < m; j++) term[j] = -a[j] * w[j] * w[j] * decay[j] * s[j] * ky[j] / k[j];
        acc[4] += sum4(term, m);
        for (int j = 0; j < m; j++) term[j] = a[j] * w[j] * w[j] * decay[j] * c[j];
        acc[5] += sum4(term, m);
        for (int j = 0; j < m; j++) term[j] = a[j] * decay[j] * c[j];
        acc[6] += sum4(term, m);
    }
    out->vel_m_s[0] = acc[0];
    out->vel_m_s[1] = acc[1];
    out->vel_m_s[2] = acc[2];
    out->acc_m_s2[0] = acc[3];
    out->acc_m_s2[1] = acc[4];
    out->acc_m_s2[2] = acc[5];
    out->pressure_pa = GS_RHO_KG_M3 * GS_G_M_S2 * acc[6];
}

double gs_wave_field_moment(const gs_wave_field *wf, int j)
{
    double m = 0.0;
    for (int i = 0; i < wf->n; i++) {
        double wj = 1.0;
        for (int p = 0; p < j; p++) wj *= wf->omega_rad_s[i];
        m += 0.5 * wf->amp_m[i] * wf->amp_m[i] * wj;
    }
    return m;
}
