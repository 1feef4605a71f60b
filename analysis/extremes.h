/* extremes: the largest tension to expect in a sea state from a record
 * shorter than it. The record's peaks (the largest value between two
 * successive up-crossings of its mean) are fitted, as excesses over the
 * mean, with a two-parameter Weibull distribution by maximum likelihood;
 * for a narrow-banded Gaussian process that is the Rayleigh distribution
 * (shape 2, scale sqrt(2) sigma), for snapping cables the shape comes out
 * smaller (heavier tail). The most probable maximum of N peaks is where the
 * fitted exceedance probability equals 1/N:
 *     x_mpm = mean + scale (ln N)^(1/shape),
 * which for the Rayleigh case is the textbook sigma sqrt(2 ln N) above the
 * mean (e.g. Naess & Moan, Stochastic Dynamics of Marine Structures, 2013).
 * N for a duration is that duration times the record's peak rate. */
#ifndef GS_EXTREMES_H
#define GS_EXTREMES_H

#include <stddef.h>

/* The peaks of x[0..n) between up-crossings of level: writes up to n values
 * into peaks (and their sample indices into idx when not NULL), returns how
 * many. Only peaks whose cycle is complete (an up-crossing on both sides)
 * are kept. */
size_t gs_extremes_peaks(const double *x, size_t n, double level, double *peaks, size_t *idx);

typedef struct gs_weibull {
    double shape; /* k */
    double scale; /* lambda, in the unit of the data */
    size_t n;     /* samples fitted (the positive ones) */
} gs_weibull;

/* Maximum-likelihood fit of y[0..n) (values <= 0 are left out). Returns 0,
 * or -1 when fewer than 3 positive values (or all equal) leave nothing to
 * fit; out is then zero. */
int gs_weibull_fit(const double *y, size_t n, gs_weibull *out);

/* P(Y > y) of the fitted distribution, y >= 0. */
double gs_weibull_exceedance(const gs_weibull *w, double y);

/* The value exceeded with probability 1/n_peaks: the most probable maximum
 * of n_peaks peaks (n_peaks > 1). */
double gs_weibull_mpm(const gs_weibull *w, double n_peaks);

typedef struct gs_extreme_estimate {
    double mean;         /* of the series: the crossing level */
    size_t n_peaks;      /* in the record */
    double peak_rate_hz; /* peaks per second of record */
    gs_weibull fit;      /* of peak - mean */
    double mpm;          /* most probable maximum over the duration asked */
    double max_observed; /* largest value of the record */
} gs_extreme_estimate;

/* Peaks of x (sampled at dt_s) above its mean, the fit, and the most
 * probable maximum over duration_s. Returns 0, or -1 when out of memory or
 * the record has too few peaks to fit (mpm is then NaN). */
int gs_extremes_estimate(const double *x, size_t n, double dt_s, double duration_s, gs_extreme_estimate *out);

#endif
