/* extremes: see extremes.h. Logarithms and powers use the project's
 * deterministic math, so a summary is the same on every machine. */
#include "extremes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "detmath.h"

size_t gs_extremes_peaks(const double *x, size_t n, double level, double *peaks, size_t *idx)
{
    size_t k = 0;
    int open = 0; /* an up-crossing has been seen */
    double best = 0;
    size_t best_i = 0;
    for (size_t i = 1; i < n; i++) {
        int up = x[i - 1] <= level && x[i] > level;
        if (up) {
            if (open) {
                peaks[k] = best;
                if (idx) idx[k] = best_i;
                k++;
            }
            open = 1;
            best = x[i];
            best_i = i;
        } else if (open && x[i] > best) {
            best = x[i];
            best_i = i;
        }
    }
    return k;
}

/* The likelihood equation of the shape, increasing in k:
 * sum y^k ln y / sum y^k - 1/k - mean(ln y). */
static double shape_equation(const double *lny, size_t n, double mean_ln, double k)
{
    double s = 0, sl = 0;
    for (size_t i = 0; i < n; i++) {
        double yk = gs_exp(k * lny[i]);
        s += yk;
        sl += yk * lny[i];
    }
    return sl / s - 1.0 / k - mean_ln;
}

int gs_weibull_fit(const double *y, size_t n, gs_weibull *out)
{
    memset(out, 0, sizeof *out);
    double *lny = malloc((n ? n : 1) * sizeof *lny);
    if (!lny) return -1;
    size_t m = 0;
    double mean_ln = 0, lmin = 0, lmax = 0;
    for (size_t i = 0; i < n; i++) {
        if (!(y[i] > 0) || !isfinite(y[i])) continue;
        double l = gs_log(y[i]);
        lny[m++] = l;
        mean_ln += l;
        if (m == 1 || l < lmin) lmin = l;
        if (m == 1 || l > lmax) lmax = l;
    }
    if (m < 3 || lmax - lmin < 1e-12) {
        free(lny);
        return -1;
    }
    mean_ln /= (double)m;
    /* scale the logs about their mean: the equation is invariant to it and
     * y^k stays in range for large k */
    for (size_t i = 0; i < m; i++) lny[i] -= mean_ln;
    double lo = 0.05, hi = 50.0;
    for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; it++) {
        double mid = 0.5 * (lo + hi);
        if (shape_equation(lny, m, 0.0, mid) > 0)
            hi = mid;
        else
            lo = mid;
    }
    double k = 0.5 * (lo + hi);
    double s = 0;
    for (size_t i = 0; i < m; i++) s += gs_exp(k * lny[i]);
    out->shape = k;
    /* lambda = (mean of y^k)^(1/k), with the logs' mean put back */
    out->scale = gs_exp(mean_ln + gs_log(s / (double)m) / k);
    out->n = m;
    free(lny);
    return 0;
}

double gs_weibull_exceedance(const gs_weibull *w, double y)
{
    if (!(y > 0)) return 1.0;
    return gs_exp(-gs_pow(y / w->scale, w->shape));
}

double gs_weibull_mpm(const gs_weibull *w, double n_peaks)
{
    if (!(n_peaks > 1)) return 0.0;
    return w->scale * gs_pow(gs_log(n_peaks), 1.0 / w->shape);
}

int gs_extremes_estimate(const double *x, size_t n, double dt_s, double duration_s, gs_extreme_estimate *out)
{
    memset(out, 0, sizeof *out);
    out->mpm = NAN;
    if (n == 0) return -1;
    double mean = 0, mx = x[0];
    for (size_t i = 0; i < n; i++) {
        mean += x[i];
        if (x[i] > mx) mx = x[i];
    }
    mean /= (double)n;
    out->mean = mean;
    out->max_observed = mx;
    double *pk = malloc(n * sizeof *pk);
    if (!pk) return -1;
    size_t np = gs_extremes_peaks(x, n, mean, pk, NULL);
    for (size_t i = 0; i < np; i++) pk[i] -= mean;
    out->n_peaks = np;
    out->peak_rate_hz = (double)np / ((double)n * dt_s);
    int rc = gs_weibull_fit(pk, np, &out->fit);
    free(pk);
    if (rc) return -1;
    out->mpm = mean + gs_weibull_mpm(&out->fit, out->peak_rate_hz * duration_s);
    return 0;
}
