/* detmath: deterministic elementary functions; see detmath.h for why.
 * Range reduction is Cody-Waite with constants split so that n*P_i is exact;
 * the polynomials are plain Taylor series taken far enough that truncation is
 * below 1e-17 on the reduced interval. */
#include "detmath.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

/* pi/2 split in three: P1 and P2 carry 30 significant bits each. */
static const double PIO2_1 = 0x1.921fb54000000p+0;
static const double PIO2_2 = 0x1.10b4611800000p-30;
static const double PIO2_3 = 0x1.313198a2e0370p-61;
static const double TWO_OVER_PI = 0x1.45f306dc9c883p-1;
/* ln 2 split: LN2_HI has 32 significant bits. */
static const double LN2_HI = 0x1.62e42fee00000p-1;
static const double LN2_LO = 0x1.a39ef35793c76p-33;
static const double INV_LN2 = 0x1.71547652b82fep+0;
/* Adding and subtracting 1.5*2^52 rounds to the nearest integer (ties to
 * even) without a library call, and the compiler keeps it as written. */
static const double ROUNDER = 0x1.8p52;

static inline double round_nearest(double x) { return (x + ROUNDER) - ROUNDER; }

/* sin r and cos r for |r| <= pi/4, Taylor to degree 17 / 18. */
static inline double sin_poly(double r)
{
    double z = r * r;
    double p = z * (-1.0 / 355687428096000.0) + 1.0 / 1307674368000.0; /* -1/17!, 1/15! */
    p = p * z - 1.0 / 6227020800.0;                                    /* 1/13! */
    p = p * z + 1.0 / 39916800.0;                                      /* 1/11! */
    p = p * z - 1.0 / 362880.0;                                        /* 1/9! */
    p = p * z + 1.0 / 5040.0;                                          /* 1/7! */
    p = p * z - 1.0 / 120.0;
    p = p * z + 1.0 / 6.0;
    return r - r * z * p;
}

static inline double cos_poly(double r)
{
    double z = r * r;
    double p = z * (1.0 / 6402373705728000.0) - 1.0 / 20922789888000.0; /* 1/18!, -1/16! */
    p = p * z + 1.0 / 87178291200.0;                                    /* 1/14! */
    p = p * z - 1.0 / 479001600.0;                                      /* -1/12! */
    p = p * z + 1.0 / 3628800.0;                                        /* 1/10! */
    p = p * z - 1.0 / 40320.0;                                          /* -1/8! */
    p = p * z + 1.0 / 720.0;
    p = p * z - 1.0 / 24.0;
    p = p * z + 0.5;
    return 1.0 - z * p;
}

static inline void sincos_one(double x, double *s, double *c)
{
    double t = x * TWO_OVER_PI + ROUNDER;
    double n = t - ROUNDER;
    double r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    double sr = sin_poly(r), cr = cos_poly(r);
    /* the quadrant n mod 4 from the low bits of t, as the vector version
     * does: (int)n would be undefined for |x| > 3e9 or NaN (issue 12) */
    uint64_t tb;
    memcpy(&tb, &t, sizeof tb);
    int q = (int)(tb & 3);
    double sv = (q & 1) ? cr : sr;
    double cv = (q & 1) ? sr : cr;
    *s = (q & 2) ? -sv : sv;
    *c = ((q + 1) & 2) ? -cv : cv;
}

void gs_sincos(double x, double *s, double *c) { sincos_one(x, s, c); }
double gs_sin(double x)
{
    double s, c;
    sincos_one(x, &s, &c);
    return s;
}
double gs_cos(double x)
{
    double s, c;
    sincos_one(x, &s, &c);
    return c;
}

/* Two lanes at a time (one SSE2 register; wider ISAs just use more) with GCC/Clang vector extensions: element-wise IEEE
 * operations only, so each lane gives exactly the scalar sincos_one result
 * (tests/test_detmath.c checks) while the compiler emits SIMD code. The
 * quadrant comes from the low bits of x * 2/pi + 1.5 * 2^52, which hold n mod 4. */
typedef double v2d __attribute__((vector_size(16)));
typedef long long v2i __attribute__((vector_size(16)));

static inline v2d v2_poly_sin(v2d r)
{
    v2d z = r * r;
    v2d p = z * (-1.0 / 355687428096000.0) + 1.0 / 1307674368000.0;
    p = p * z - 1.0 / 6227020800.0;
    p = p * z + 1.0 / 39916800.0;
    p = p * z - 1.0 / 362880.0;
    p = p * z + 1.0 / 5040.0;
    p = p * z - 1.0 / 120.0;
    p = p * z + 1.0 / 6.0;
    return r - r * z * p;
}

static inline v2d v2_poly_cos(v2d r)
{
    v2d z = r * r;
    v2d p = z * (1.0 / 6402373705728000.0) - 1.0 / 20922789888000.0;
    p = p * z + 1.0 / 87178291200.0;
    p = p * z - 1.0 / 479001600.0;
    p = p * z + 1.0 / 3628800.0;
    p = p * z - 1.0 / 40320.0;
    p = p * z + 1.0 / 720.0;
    p = p * z - 1.0 / 24.0;
    p = p * z + 0.5;
    return 1.0 - z * p;
}

static inline void v2_sincos(v2d x, v2d *s, v2d *c)
{
    v2d t = x * TWO_OVER_PI + ROUNDER;
    v2d n = t - ROUNDER;
    v2d r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    v2d sr = v2_poly_sin(r), cr = v2_poly_cos(r);
    v2i q = (v2i)t & 3;
    v2i swap = (q & 1) != 0, neg_s = (q & 2) != 0, neg_c = ((q + 1) & 2) != 0;
    v2i sv = (swap & (v2i)cr) | (~swap & (v2i)sr);
    v2i cv = (swap & (v2i)sr) | (~swap & (v2i)cr);
    const v2i sign = {(long long)0x8000000000000000ull, (long long)0x8000000000000000ull};
    *s = (v2d)(sv ^ (neg_s & sign));
    *c = (v2d)(cv ^ (neg_c & sign));
}

void gs_sincos_batch(int n, const double *x, double *s, double *c)
{
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        v2d xv, sv, cv;
        memcpy(&xv, x + i, sizeof xv);
        v2_sincos(xv, &sv, &cv);
        if (s) memcpy(s + i, &sv, sizeof sv);
        if (c) memcpy(c + i, &cv, sizeof cv);
    }
    for (; i < n; i++) {
        double si, ci;
        sincos_one(x[i], &si, &ci);
        if (s) s[i] = si;
        if (c) c[i] = ci;
    }
}

static inline double exp_one(double x)
{
    if (x != x) return x; /* NaN: (int64_t)n below would be undefined */
    if (x < -708.0) return 0.0;
    if (x > 709.0) return 1.0 / 0.0;
    double n = round_nearest(x * INV_LN2);
    double r = (x - n * LN2_HI) - n * LN2_LO; /* |r| <= ln2/2 */
    double p = 1.0 / 6227020800.0;            /* 1/13! */
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    /* multiply by 2^n in two halves so that n near -1022 stays normal */
    int64_t ni = (int64_t)n;
    int64_t n1 = ni / 2, n2 = ni - n1;
    uint64_t b1 = (uint64_t)(n1 + 1023) << 52, b2 = (uint64_t)(n2 + 1023) << 52;
    double f1, f2;
    memcpy(&f1, &b1, sizeof f1);
    memcpy(&f2, &b2, sizeof f2);
    return p * f1 * f2;
}

double gs_exp(double x) { return exp_one(x); }

void gs_exp_batch(int n, const double *x, double *out)
{
    for (int i = 0; i < n; i++) out[i] = exp_one(x[i]);
}

double gs_log(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    int e = (int)((b >> 52) & 0x7ff);
    if (e == 0) { /* subnormal: scale up first */
        x *= 0x1p54;
        memcpy(&b, &x, sizeof b);
        e = (int)((b >> 52) & 0x7ff) - 54;
    }
    e -= 1023;
    b = (b & 0x000fffffffffffffull) | 0x3ff0000000000000ull; /* m in [1,2) */
    double m;
    memcpy(&m, &b, sizeof m);
    if (m > 1.4142135623730951) {
        m *= 0.5;
        e += 1;
    }
    double s = (m - 1.0) / (m + 1.0);
    double z = s * s;
    double p = 1.0 / 23.0;
    p = p * z + 1.0 / 21.0;
    p = p * z + 1.0 / 19.0;
    p = p * z + 1.0 / 17.0;
    p = p * z + 1.0 / 15.0;
    p = p * z + 1.0 / 13.0;
    p = p * z + 1.0 / 11.0;
    p = p * z + 1.0 / 9.0;
    p = p * z + 1.0 / 7.0;
    p = p * z + 1.0 / 5.0;
    p = p * z + 1.0 / 3.0;
    double lm = 2.0 * s + 2.0 * s * z * p;
    return (double)e * LN2_HI + ((double)e * LN2_LO + lm);
}

double gs_pow(double x, double y) { return gs_exp(y * gs_log(x)); }

/* atan(a) for 0 <= a <= 1: above tan(pi/12) use atan(a) = pi/6 + atan((sqrt3 a - 1)/(sqrt3 + a)),
 * then the odd series to t^27 (|t| <= 0.268: truncation below 1e-17). */
static double atan_unit(double a)
{
    static const double SQRT3 = 1.7320508075688772, PI_6 = 0.52359877559829887;
    double base = 0.0, t = a;
    if (a > 0.2679491924311227) {
        t = (SQRT3 * a - 1.0) / (SQRT3 + a);
        base = PI_6;
    }
    double z = t * t, p = 1.0 / 27.0;
    for (int k = 25; k >= 1; k -= 2) p = p * -z + 1.0 / k;
    return base + t * p;
}

double gs_atan2(double y, double x)
{
    static const double PI = 3.14159265358979323846, PI_2 = 1.57079632679489662;
    double ax = fabs(x), ay = fabs(y);
    if (ax == 0.0 && ay == 0.0) return 0.0;
    double r = ay <= ax ? atan_unit(ay / ax) : PI_2 - atan_unit(ax / ay);
    if (x < 0.0) r = PI - r;
    return y < 0.0 ? -r : r;
}
