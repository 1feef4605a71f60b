/* rao: building and evaluating the first-order force tables; see rao.h.
 * Re/Im are interpolated linearly in heading (and, for WAMIT data, in
 * frequency), never Mod/Pha, which avoids phase unwrapping (as MSS does). */
#include "rao.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "detmath.h"

#define N_HEAD 180 /* 2 deg steps */

static double sinc(double u) { return fabs(u) < 1e-8 ? 1.0 - u * u / 6.0 : gs_sin(u) / u; }

/* J(a, c) = int_{-c}^{c} x sin(a x) dx / 2 ... = sin(ac)/a^2 - c cos(ac)/a, -> a c^3/3. */
static double jfun(double a, double c)
{
    if (fabs(a * c) < 1e-4) return a * c * c * c / 3.0;
    double s, co;
    gs_sincos(a * c, &s, &co);
    return s / (a * a) - c * co / a;
}

void gs_rao_box(double omega, double beta, const gs_vehicle *v, int diffraction, double re[GS_MODES],
                double im[GS_MODES])
{
    const double rho = GS_RHO_KG_M3, g = GS_G_M_S2;
    double L = v->sf.body.length_m, B = v->sf.body.beam_m;
    double T = gs_vehicle_sf_static_draft_m(v);
    double awp = v->sf.waterplane_area_m2;
    double k = omega * omega / g;
    double sb, cb;
    gs_sincos(beta, &sb, &cb);
    double kx = k * cb, ky = k * sb;
    double ekt = gs_exp(-k * T);
    double h = k * T < 1e-8 ? T : (1.0 - ekt) / k;
    double sx = sinc(0.5 * kx * L), sy = sinc(0.5 * ky * B);
    double vol = awp * T;
    double f1 = 2.0 * rho * g * B * h * sy * gs_sin(0.5 * kx * L);
    double f2 = 2.0 * rho * g * L * h * sx * gs_sin(0.5 * ky * B);
    /* heave on the real waterplane (A_wp / LB of the box), z up, in phase with eta */
    double f3 = rho * g * awp * ekt * sx * sy;
    double n6 =
        4.0 * rho * g * h * (gs_sin(0.5 * ky * B) * jfun(kx, 0.5 * L) - gs_sin(0.5 * kx * L) * jfun(ky, 0.5 * B));
    if (diffraction) {
        /* G.I. Taylor long-wave scattering: added mass x fluid acceleration */
        f1 *= 1.0 + v->sf.body.added_mass_surge_kg / (rho * vol);
        f2 *= 1.0 + v->sf.body.added_mass_sway_kg / (rho * vol);
        f3 -= v->sf.body.added_mass_heave_kg * omega * omega * gs_exp(-0.5 * k * T) * sx * sy;
    }
    /* surge/sway lead the elevation by 90 deg: a cos(phi + 90) = Re{i a e^{i phi}} */
    re[GS_MODE_SURGE] = 0.0;
    im[GS_MODE_SURGE] = f1;
    re[GS_MODE_SWAY] = 0.0;
    im[GS_MODE_SWAY] = f2;
    re[GS_MODE_HEAVE] = -f3; /* z down */
    im[GS_MODE_HEAVE] = 0.0;
    re[GS_MODE_YAW] = n6;
    im[GS_MODE_YAW] = 0.0;
}

static int table_alloc(gs_rao_table *t, int n_comp, gs_error *err)
{
    memset(t, 0, sizeof *t);
    t->n_comp = n_comp;
    t->n_head = N_HEAD;
    t->d_head_rad = 2.0 * GS_PI / N_HEAD;
    size_t sz = (size_t)N_HEAD * GS_MODES * (size_t)(n_comp > 0 ? n_comp : 1);
    /* Not zeroed: every element is written before it is read (a WAMIT table
     * whole here, a box table row by row on first use, row_need). Zeroing
     * 2 x 1.1 MB for a 128-component sea was 12 % of a 1 s run's
     * instructions and put pages in memory that the rows never used. */
    t->re = malloc(sz * sizeof(double));
    t->im = malloc(sz * sizeof(double));
    if (!t->re || !t->im) {
        gs_rao_table_free(t);
        return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory for the RAO table");
    }
    return 0;
}

static size_t idx(const gs_rao_table *t, int head, int mode, int comp)
{
    return ((size_t)head * GS_MODES + (size_t)mode) * (size_t)t->n_comp + (size_t)comp;
}

static void table_finish(gs_rao_table *t, const gs_wave_field *wf);

int gs_rao_table_make_box(gs_rao_table *t, const gs_wave_field *wf, const gs_vehicle *v, int diffraction, gs_error *err)
{
    if (table_alloc(t, wf->n, err)) return -1;
    t->row_ready = calloc((size_t)t->n_head, 1);
    if (!t->row_ready) {
        gs_rao_table_free(t);
        return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory for the RAO table");
    }
    t->wf = wf;
    t->vehicle = *v;
    t->diffraction = diffraction;
    table_finish(t, wf);
    return 0;
}

/* Row h of a box table: the transfer functions at heading h times the
 * amplitudes, the same operations in the same order as for a whole table. */
static void box_row_fill(const gs_rao_table *t, int h)
{
    const gs_wave_field *wf = t->wf;
    for (int i = 0; i < wf->n; i++) {
        double re[GS_MODES], im[GS_MODES];
        gs_rao_box(wf->omega_rad_s[i], h * t->d_head_rad, &t->vehicle, t->diffraction, re, im);
        for (int m = 0; m < GS_MODES; m++) {
            t->re[idx(t, h, m, i)] = re[m] * wf->amp_m[i];
            t->im[idx(t, h, m, i)] = im[m] * wf->amp_m[i];
        }
    }
    t->row_ready[h] = 1;
}

static inline void row_need(const gs_rao_table *t, int h)
{
    if (t->row_ready && !t->row_ready[h]) box_row_fill(t, h);
}

void gs_rao_table_free(gs_rao_table *t)
{
    free(t->re);
    free(t->im);
    free(t->row_ready);
    memset(t, 0, sizeof *t);
}

/* Fixed-order sum of R[i] c[i] - I[i] s[i] (four interleaved partial sums). */
static double dot_re(int n, const double *R, const double *I, const double *c, const double *s)
{
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        a0 += R[i] * c[i] - I[i] * s[i];
        a1 += R[i + 1] * c[i + 1] - I[i + 1] * s[i + 1];
        a2 += R[i + 2] * c[i + 2] - I[i + 2] * s[i + 2];
        a3 += R[i + 3] * c[i + 3] - I[i + 3] * s[i + 3];
    }
    for (; i < n; i++) a0 += R[i] * c[i] - I[i] * s[i];
    return (a0 + a1) + (a2 + a3);
}

/* Position of relative heading beta in the table: rows h0, h1 and weight w1. */
void gs_rao_head_weights(const gs_rao_table *t, double beta, int *h0, int *h1, double *w1)
{
    double u = beta / t->d_head_rad;
    u -= t->n_head * floor(u / t->n_head); /* [0, n_head) */
    /* ... except for a non-finite or huge heading (a run blowing up), where
     * the cast below would be undefined and index out of the table: use
     * row 0; the step's blow-up check then stops the run (issue 12) */
    if (!(u >= 0.0 && u < t->n_head)) u = 0.0;
    int h = (int)u;
    if (h >= t->n_head) h = 0;
    *h0 = h;
    *h1 = h + 1 == t->n_head ? 0 : h + 1;
    *w1 = u - h;
}

void gs_rao_forces(const gs_rao_table *t, const gs_wave_field *wf, double psi, const double *cph, const double *sph,
                   double f[GS_MODES])
{
    int n = wf->n;
    if (t->one_direction) {
        /* long-crested sea: one pair of rows for all components */
        int h0, h1;
        double w1;
        gs_rao_head_weights(t, wf->dir_rad[0] - psi, &h0, &h1, &w1);
        row_need(t, h0);
        row_need(t, h1);
        for (int m = 0; m < GS_MODES; m++) {
            double f0 = dot_re(n, t->re + idx(t, h0, m, 0), t->im + idx(t, h0, m, 0), cph, sph);
            double f1 = dot_re(n, t->re + idx(t, h1, m, 0), t->im + idx(t, h1, m, 0), cph, sph);
            f[m] = (1.0 - w1) * f0 + w1 * f1;
        }
        return;
    }
    double acc[GS_MODES][4];
    memset(acc, 0, sizeof acc);
    for (int i = 0; i < n; i++) {
        int h0, h1;
        double w1;
        gs_rao_head_weights(t, wf->dir_rad[i] - psi, &h0, &h1, &w1);
        row_need(t, h0);
        row_need(t, h1);
        double w0 = 1.0 - w1;
        for (int m = 0; m < GS_MODES; m++) {
            double re = w0 * t->re[idx(t, h0, m, i)] + w1 * t->re[idx(t, h1, m, i)];
            double im = w0 * t->im[idx(t, h0, m, i)] + w1 * t->im[idx(t, h1, m, i)];
            acc[m][i & 3] += re * cph[i] - im * sph[i]; /* Re{(re + i im)(cos + i sin)} */
        }
    }
    for (int m = 0; m < GS_MODES; m++) f[m] = (acc[m][0] + acc[m][1]) + (acc[m][2] + acc[m][3]);
}

const double *gs_rao_row_re(const gs_rao_table *t, int head, int mode)
{
    row_need(t, head);
    return t->re + idx(t, head, mode, 0);
}

const double *gs_rao_row_im(const gs_rao_table *t, int head, int mode)
{
    row_need(t, head);
    return t->im + idx(t, head, mode, 0);
}

/* Scales the table by the component amplitudes (the sums then need only the
 * phases; box rows are scaled as they are filled) and notes whether the sea
 * is long-crested. */
static void table_finish(gs_rao_table *t, const gs_wave_field *wf)
{
    for (int h = 0; h < t->n_head && !t->row_ready; h++)
        for (int m = 0; m < GS_MODES; m++)
            for (int i = 0; i < wf->n; i++) {
                t->re[idx(t, h, m, i)] *= wf->amp_m[i];
                t->im[idx(t, h, m, i)] *= wf->amp_m[i];
            }
    t->one_direction = 1;
    for (int i = 1; i < wf->n; i++)
        if (wf->dir_rad[i] != wf->dir_rad[0]) t->one_direction = 0;
}

/* ---- WAMIT .3 data onto the component frequencies ---- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Sorted unique values of v[0..n) into out; returns the count. */
static int unique_sorted(const double *v, int n, double *out)
{
    memcpy(out, v, (size_t)n * sizeof *out);
    qsort(out, (size_t)n, sizeof *out, cmp_double);
    int m = 0;
    for (int i = 0; i < n; i++)
        if (m == 0 || out[i] - out[m - 1] > 1e-9) out[m++] = out[i];
    return m;
}

static int find_index(const double *v, int n, double x)
{
    for (int i = 0; i < n; i++)
        if (fabs(v[i] - x) <= 1e-9) return i;
    return -1;
}

/* Bracket x in the sorted grid g[0..n): lower index and weight of the upper.
 * Outside the grid the end value is held (documented in docs/model.md). */
static void bracket(const double *g, int n, double x, int *i0, double *w)
{
    if (n == 1 || x <= g[0]) {
        *i0 = 0;
        *w = 0.0;
        return;
    }
    if (x >= g[n - 1]) {
        *i0 = n - 2;
        *w = 1.0;
        return;
    }
    int i = 0;
    while (i + 1 < n - 1 && g[i + 1] <= x) i++;
    *i0 = i;
    *w = (x - g[i]) / (g[i + 1] - g[i]);
}

typedef struct wamit_grid {
    int nw, nb;
    double *omega;   /* ascending */
    double *head;    /* ascending, deg, in [0, 360) */
    double *re, *im; /* [mode 0..3][iw][ib] in glidesim axes, dimensional */
    unsigned char *have;
} wamit_grid;

static const int WAMIT_MODE[GS_MODES] = {1, 2, 3, 6};
/* WAMIT z up / y port -> z down / y starboard */
static const double MODE_SIGN[GS_MODES] = {1.0, -1.0, -1.0, -1.0};

static int grid_fill(wamit_grid *g, const gs_rao_data *d, gs_error *err)
{
    const double rho_g = GS_RHO_KG_M3 * GS_G_M_S2;
    for (int r = 0; r < d->n; r++) {
        int m = -1;
        for (int k = 0; k < GS_MODES; k++)
            if (d->mode[r] == WAMIT_MODE[k]) m = k;
        if (m < 0 || d->period_s[r] <= 0.0) continue;
        int iw = find_index(g->omega, g->nw, 2.0 * GS_PI / d->period_s[r]);
        double hb = fmod(fmod(d->heading_deg[r], 360.0) + 360.0, 360.0);
        int ib = find_index(g->head, g->nb, hb);
        double l2 = d->ulen_m * d->ulen_m;
        double scale = rho_g * (m == GS_MODE_YAW ? l2 * d->ulen_m : l2) * MODE_SIGN[m];
        size_t k = ((size_t)m * (size_t)g->nw + (size_t)iw) * (size_t)g->nb + (size_t)ib;
        g->re[k] = scale * d->re[r];
        g->im[k] = scale * d->im[r];
        g->have[k] = 1;
    }
    size_t total = (size_t)GS_MODES * (size_t)g->nw * (size_t)g->nb;
    for (size_t k = 0; k < total; k++)
        if (!g->have[k]) {
            int m = (int)(k / ((size_t)g->nw * (size_t)g->nb));
            return gs_error_set(err, GS_ERR_INPUT, d->path, 0, "sea.rao_file",
                                "incomplete grid: mode %d lacks some period/heading pairs "
                                "(need modes 1, 2, 3, 6 at every period and heading)",
                                WAMIT_MODE[m]);
        }
    return 0;
}

/* WAMIT value at (omega, WAMIT heading in deg), bilinear; headings only on
 * 0..180 are mirrored by port-starboard symmetry. */
static void grid_eval(const wamit_grid *g, int m, double omega, double hw, double *re, double *im)
{
    double sign = 1.0;
    hw = fmod(fmod(hw, 360.0) + 360.0, 360.0);
    if (g->head[g->nb - 1] <= 180.0 + 1e-9 && hw > 180.0) {
        hw = 360.0 - hw;
        if (m == GS_MODE_SWAY || m == GS_MODE_YAW) sign = -1.0;
    }
    int iw, ib;
    double ww, wb;
    bracket(g->omega, g->nw, omega, &iw, &ww);
    bracket(g->head, g->nb, hw, &ib, &wb);
    int iw1 = g->nw > 1 ? iw + 1 : iw, ib1 = g->nb > 1 ? ib + 1 : ib;
    const double *R = g->re + (size_t)m * g->nw * g->nb, *I = g->im + (size_t)m * g->nw * g->nb;
#define AT(A, a, b) A[(size_t)(a)*g->nb + (size_t)(b)]
    *re = sign * ((1 - ww) * ((1 - wb) * AT(R, iw, ib) + wb * AT(R, iw, ib1)) +
                  ww * ((1 - wb) * AT(R, iw1, ib) + wb * AT(R, iw1, ib1)));
    *im = sign * ((1 - ww) * ((1 - wb) * AT(I, iw, ib) + wb * AT(I, iw, ib1)) +
                  ww * ((1 - wb) * AT(I, iw1, ib) + wb * AT(I, iw1, ib1)));
#undef AT
}

int gs_rao_table_make_wamit(gs_rao_table *t, const gs_wave_field *wf, const gs_rao_data *d, gs_error *err)
{
    wamit_grid g = {0};
    double *tmp = malloc((size_t)(d->n > 0 ? d->n : 1) * sizeof *tmp);
    g.omega = malloc((size_t)(d->n > 0 ? d->n : 1) * sizeof *g.omega);
    g.head = malloc((size_t)(d->n > 0 ? d->n : 1) * sizeof *g.head);
    int rc = -1;
    if (!tmp || !g.omega || !g.head) {
        gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
        goto done;
    }
    int n = 0;
    for (int r = 0; r < d->n; r++)
        if (d->period_s[r] > 0.0) tmp[n++] = 2.0 * GS_PI / d->period_s[r];
    g.nw = unique_sorted(tmp, n, g.omega);
    for (int r = 0; r < d->n; r++) tmp[r] = fmod(fmod(d->heading_deg[r], 360.0) + 360.0, 360.0);
    g.nb = unique_sorted(tmp, d->n, g.head);
    if (g.nw < 1 || g.nb < 1) {
        gs_error_set(err, GS_ERR_INPUT, d->path, 0, "sea.rao_file", "no usable records (positive periods)");
        goto done;
    }
    size_t total = (size_t)GS_MODES * (size_t)g.nw * (size_t)g.nb;
    g.re = calloc(total, sizeof(double));
    g.im = calloc(total, sizeof(double));
    g.have = calloc(total, 1);
    if (!g.re || !g.im || !g.have) {
        gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
        goto done;
    }
    if (grid_fill(&g, d, err)) goto done;
    if (table_alloc(t, wf->n, err)) goto done;
    for (int h = 0; h < t->n_head; h++)
        for (int i = 0; i < wf->n; i++)
            for (int m = 0; m < GS_MODES; m++) {
                /* glidesim heading (clockwise) -> WAMIT heading (counter-clockwise) */
                double hw = -h * t->d_head_rad / GS_DEG;
                grid_eval(&g, m, wf->omega_rad_s[i], hw, &t->re[idx(t, h, m, i)], &t->im[idx(t, h, m, i)]);
            }
    table_finish(t, wf);
    rc = 0;
done:
    free(tmp);
    free(g.omega);
    free(g.head);
    free(g.re);
    free(g.im);
    free(g.have);
    return rc;
}
