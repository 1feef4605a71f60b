/* format_g9: see format_g9.h. The value is scaled by an exact power of ten
 * into [1e8, 1e9) in long double (64-bit mantissa, one rounding: relative
 * error below 2^-63), rounded to an integer of nine digits, and laid out as
 * %g does (fixed notation for decimal exponents -4..8, else d.dddde+XX;
 * trailing zeros and a bare decimal point dropped). If the scaled value is
 * within 1e-6 of a rounding tie the error could matter, and snprintf
 * decides. */
#include "format_g9.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#if LDBL_MANT_DIG >= 64
/* 10^0 .. 10^27, each exact in a 64-bit mantissa (5^27 < 2^63). */
static const long double P10[28] = {1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
                                    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
                                    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
#define K_MAX 27

/* a * 10^k for |k| <= K_MAX */
static long double scale(long double a, int k) { return k >= 0 ? a * P10[k] : a / P10[-k]; }

/* The nine digits of |v| and its decimal exponent x (|v| ~ d.dddddddd 10^x);
 * 0, or -1 when this path cannot decide. */
static int digits9(double v, unsigned long *n_out, int *x_out)
{
    if (!isfinite(v) || v == 0.0) return -1;
    long double a = fabsl((long double)v);
    int e2;
    frexp(fabs(v), &e2);
    /* first guess of floor(log10 a) from the binary exponent, then exact
     * correction against the range of the scaled value */
    int x = (int)floor((e2 - 1) * 0.30102999566398120);
    long double s = 0;
    for (int tries = 0; tries < 3; tries++) {
        int k = 8 - x;
        if (k > K_MAX || k < -K_MAX) return -1;
        s = scale(a, k);
        if (s < 1e8L)
            x--;
        else if (s >= 1e9L)
            x++;
        else
            break;
    }
    if (s < 1e8L || s >= 1e9L) return -1;
    long double fl = floorl(s), frac = s - fl;
    if (fabsl(frac - 0.5L) < 1e-6L) return -1;
    unsigned long n = (unsigned long)fl + (frac > 0.5L);
    if (n == 1000000000UL) {
        n = 100000000UL;
        x++;
    }
    *n_out = n;
    *x_out = x;
    return 0;
}

int gs_format_g9(char *buf, double v)
{
    unsigned long n;
    int x;
    if (digits9(v, &n, &x)) return snprintf(buf, GS_G9_BUF, "%.9g", v);
    char d[9];
    for (int i = 8; i >= 0; i--) {
        d[i] = (char)('0' + n % 10);
        n /= 10;
    }
    int nd = 9; /* significant digits after dropping trailing zeros */
    while (nd > 1 && d[nd - 1] == '0') nd--;
    char *p = buf;
    if (signbit(v)) *p++ = '-';
    if (x >= -4 && x < 9) {
        if (x >= 0) {
            for (int i = 0; i <= x; i++) *p++ = d[i];
            if (nd > x + 1) {
                *p++ = '.';
                for (int i = x + 1; i < nd; i++) *p++ = d[i];
            }
        } else {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -x - 1; i++) *p++ = '0';
            for (int i = 0; i < nd; i++) *p++ = d[i];
        }
    } else {
        *p++ = d[0];
        if (nd > 1) {
            *p++ = '.';
            for (int i = 1; i < nd; i++) *p++ = d[i];
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        int ax = x < 0 ? -x : x;
        if (ax >= 100) *p++ = (char)('0' + ax / 100);
        *p++ = (char)('0' + ax / 10 % 10);
        *p++ = (char)('0' + ax % 10);
    }
    *p = '\0';
    return (int)(p - buf);
}
#else
int gs_format_g9(char *buf, double v) { return snprintf(buf, GS_G9_BUF, "%.9g", v); }
#endif
