/* sea_mesh: separable evaluation of the wave field on a graded tensor grid
 * (see sea_mesh.h for why). */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "../sim/detmath.h"
#include "sea_mesh.h"

/* Growth ratio r with d0 (r^m - 1) / (r - 1) = extent, by bisection (the
 * left side increases with r). */
static double growth_ratio(double d0, int m, double extent)
{
    if (d0 * m >= extent) return 1.0;
    double lo = 1.0, hi = 2.0;
    for (int it = 0; it < 200; it++) {
        double r = 0.5 * (lo + hi), s = 0.0, p = 1.0;
        for (int i = 0; i < m; i++) {
            s += p;
            p *= r;
        }
        if (d0 * s > extent)
            hi = r;
        else
            lo = r;
    }
    return 0.5 * (lo + hi);
}

static void build_axis(gs_sea_mesh *m)
{
    int half = (m->n - 1) / 2;
    double d0 = m->desc.spacing_min_m, r = growth_ratio(d0, half, m->desc.extent_m);
    double x = 0.0, d = d0;
    m->offset_m[half] = 0.0;
    for (int i = 1; i <= half; i++) {
        x += d;
        d *= r;
        m->offset_m[half + i] = x;
        m->offset_m[half - i] = -x;
    }
    for (int i = 0; i < m->n; i++) {
        double a = i > 0 ? m->offset_m[i] - m->offset_m[i - 1] : 0.0;
        double b = i < m->n - 1 ? m->offset_m[i + 1] - m->offset_m[i] : 0.0;
        m->spacing_m[i] = a > b ? a : b;
    }
}

static void build_indices(gs_sea_mesh *m)
{
    int n = m->n, k = 0;
    for (int r = 0; r < n - 1; r++)
        for (int c = 0; c < n - 1; c++) {
            unsigned a = (unsigned)(r * n + c), b = a + 1, d = a + (unsigned)n, e = d + 1;
            /* split along the diagonal pointing away from the centre so the
             * four quadrants are mirror images */
            int flip = (r < n / 2) != (c < n / 2);
            if (flip) {
                unsigned t[6] = {a, b, e, a, e, d};
                memcpy(m->indices + k, t, sizeof t);
            } else {
                unsigned t[6] = {a, b, d, b, e, d};
                memcpy(m->indices + k, t, sizeof t);
            }
            k += 6;
        }
    m->index_count = k;
}

int gs_sea_mesh_make(gs_sea_mesh *m, const gs_sea_mesh_desc *desc)
{
    memset(m, 0, sizeof *m);
    m->desc = *desc;
    if (m->desc.nodes <= 0) m->desc.nodes = 181;
    if (m->desc.nodes % 2 == 0) m->desc.nodes++;
    if (m->desc.spacing_min_m <= 0) m->desc.spacing_min_m = 0.25;
    if (m->desc.extent_m <= 0) m->desc.extent_m = 2500.0;
    if (m->desc.threads <= 0) m->desc.threads = 2;
    int n = m->n = m->desc.nodes;
    size_t nn = (size_t)n * (size_t)n;
    m->offset_m = malloc(sizeof(double) * (size_t)n);
    m->spacing_m = malloc(sizeof(double) * (size_t)n);
    m->indices = malloc(sizeof(unsigned) * 6 * (size_t)(n - 1) * (size_t)(n - 1));
    m->eta_m = malloc(sizeof(double) * nn);
    m->deta_dn = malloc(sizeof(double) * nn);
    m->deta_de = malloc(sizeof(double) * nn);
    if (!m->offset_m || !m->spacing_m || !m->indices || !m->eta_m || !m->deta_dn || !m->deta_de) {
        gs_sea_mesh_free(m);
        return -1;
    }
    build_axis(m);
    build_indices(m);
    return 0;
}

void gs_sea_mesh_free(gs_sea_mesh *m)
{
    free(m->offset_m);
    free(m->spacing_m);
    free(m->indices);
    free(m->eta_m);
    free(m->deta_dn);
    free(m->deta_de);
    free(m->col_re);
    free(m->col_im);
    free(m->row_re);
    free(m->row_im);
    free(m->amp_re);
    free(m->amp_im);
    memset(m, 0, sizeof *m);
}

double gs_sea_mesh_fade(double k_axis_rad_m, double spacing_m)
{
    /* q: phase advance per node along this axis (pi is Nyquist). Fully kept
     * up to 0.6 rad (> 10 nodes per wavelength), gone at 1.6 rad. */
    double q = fabs(k_axis_rad_m) * spacing_m;
    if (q <= 0.6) return 1.0;
    if (q >= 1.6) return 0.0;
    double s = (q - 0.6) / 1.0;
    return 1.0 - s * s * (3.0 - 2.0 * s);
}

double gs_sea_mesh_node_north(const gs_sea_mesh *m, int row) { return m->centre_north_m + m->offset_m[row]; }
double gs_sea_mesh_node_east(const gs_sea_mesh *m, int col) { return m->centre_east_m + m->offset_m[col]; }

static int ensure_scratch(gs_sea_mesh *m, int ncomp)
{
    if (m->ncomp == ncomp && m->col_re) return 0;
    size_t cn = (size_t)ncomp * (size_t)m->n;
    double **bufs[6] = {&m->col_re, &m->col_im, &m->row_re, &m->row_im, &m->amp_re, &m->amp_im};
    size_t sizes[6] = {cn, cn, cn, cn, (size_t)ncomp, (size_t)ncomp};
    for (int i = 0; i < 6; i++) {
        free(*bufs[i]);
        *bufs[i] = malloc(sizeof(double) * (sizes[i] ? sizes[i] : 1));
        if (!*bufs[i]) return -1;
    }
    m->ncomp = ncomp;
    return 0;
}

/* Axis factors e^{-i k x} * fade for every node (stored node-major: the
 * inner loop over components is contiguous). */
static void axis_factors(const gs_sea_mesh *m, const double *k, int ncomp, double centre, double *re, double *im,
                         double *scratch)
{
    for (int node = 0; node < m->n; node++) {
        double x = centre + m->offset_m[node];
        double *s = scratch, *c = scratch + ncomp;
        for (int i = 0; i < ncomp; i++) s[i] = -k[i] * x;
        gs_sincos_batch(ncomp, s, s, c);
        double *r = re + (size_t)node * (size_t)ncomp, *q = im + (size_t)node * (size_t)ncomp;
        for (int i = 0; i < ncomp; i++) {
            double f = gs_sea_mesh_fade(k[i], m->spacing_m[node]);
            r[i] = c[i] * f;
            q[i] = s[i] * f;
        }
    }
}

typedef struct row_job {
    gs_sea_mesh *m;
    const gs_wave_field *wf;
    int row0, row1;
} row_job;

/* eta = Re sum B_i X_i, with B_i = A_i Y_i (row) and X_i (column);
 * d(eta)/dx = sum kx_i Im(B_i X_i), likewise y (a cos(phi), dphi/dx = -kx). */
static void *row_worker(void *arg)
{
    row_job *job = arg;
    gs_sea_mesh *m = job->m;
    int nc = m->ncomp, n = m->n;
    const double *kx = job->wf->kx, *ky = job->wf->ky;
    double *br = malloc(sizeof(double) * 6 * (size_t)nc);
    if (!br) return (void *)1;
    double *bi = br + nc, *bxr = bi + nc, *bxi = bxr + nc, *byr = bxi + nc, *byi = byr + nc;
    for (int row = job->row0; row < job->row1; row++) {
        const double *yr = m->row_re + (size_t)row * (size_t)nc, *yi = m->row_im + (size_t)row * (size_t)nc;
        for (int i = 0; i < nc; i++) {
            br[i] = m->amp_re[i] * yr[i] - m->amp_im[i] * yi[i];
            bi[i] = m->amp_re[i] * yi[i] + m->amp_im[i] * yr[i];
            bxr[i] = br[i] * kx[i];
            bxi[i] = bi[i] * kx[i];
            byr[i] = br[i] * ky[i];
            byi[i] = bi[i] * ky[i];
        }
        for (int col = 0; col < n; col++) {
            const double *xr = m->col_re + (size_t)col * (size_t)nc, *xi = m->col_im + (size_t)col * (size_t)nc;
            double e = 0.0, gx = 0.0, gy = 0.0;
            for (int i = 0; i < nc; i++) {
                e += br[i] * xr[i] - bi[i] * xi[i];
                gx += bxr[i] * xi[i] + bxi[i] * xr[i];
                gy += byr[i] * xi[i] + byi[i] * xr[i];
            }
            size_t v = (size_t)row * (size_t)n + (size_t)col;
            m->eta_m[v] = e;
            m->deta_dn[v] = gx;
            m->deta_de[v] = gy;
        }
    }
    free(br);
    return NULL;
}

int gs_sea_mesh_update(gs_sea_mesh *m, const gs_wave_field *wf, double cn, double ce, double t)
{
    int nc = wf->n;
    m->centre_north_m = cn;
    m->centre_east_m = ce;
    m->t_s = t;
    if (nc == 0) {
        size_t nn = (size_t)m->n * (size_t)m->n;
        memset(m->eta_m, 0, nn * sizeof(double));
        memset(m->deta_dn, 0, nn * sizeof(double));
        memset(m->deta_de, 0, nn * sizeof(double));
        return 0;
    }
    if (ensure_scratch(m, nc) != 0) return -1;
    double *scratch = malloc(sizeof(double) * 2 * (size_t)nc);
    if (!scratch) return -1;
    for (int i = 0; i < nc; i++) scratch[i] = wf->omega_rad_s[i] * t + wf->phase_rad[i];
    gs_sincos_batch(nc, scratch, m->amp_im, m->amp_re);
    for (int i = 0; i < nc; i++) {
        m->amp_re[i] *= wf->amp_m[i];
        m->amp_im[i] *= wf->amp_m[i];
    }
    /* rows run north (x), columns east (y) */
    axis_factors(m, wf->kx, nc, cn, m->row_re, m->row_im, scratch);
    axis_factors(m, wf->ky, nc, ce, m->col_re, m->col_im, scratch);
    free(scratch);

    int nt = m->desc.threads;
    if (nt > m->n) nt = m->n;
    pthread_t tid[16];
    row_job jobs[16];
    if (nt > 16) nt = 16;
    int failed = 0;
    for (int k = 0; k < nt; k++) {
        jobs[k] = (row_job){m, wf, m->n * k / nt, m->n * (k + 1) / nt};
        if (k > 0 && pthread_create(&tid[k], NULL, row_worker, &jobs[k]) != 0) {
            /* no thread: do those rows here; same numbers either way */
            failed |= row_worker(&jobs[k]) != NULL;
            tid[k] = 0;
            jobs[k].row0 = jobs[k].row1;
        }
    }
    failed |= row_worker(&jobs[0]) != NULL;
    for (int k = 1; k < nt; k++)
        if (jobs[k].row0 != jobs[k].row1) {
            void *ret;
            pthread_join(tid[k], &ret);
            failed |= ret != NULL;
        }
    return failed ? -1 : 0;
}
