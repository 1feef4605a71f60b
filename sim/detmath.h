/* detmath: deterministic elementary functions (sin, cos, exp, log, pow).
 *
 * Why our own: the C library's sin/exp may differ by an ulp between libc
 * versions and vendors, and then "same seed, same sea" stops being true
 * across machines. These use only +, -, *, / and exact bit tricks, so with
 * -ffp-contract=off they give the same bits on every IEEE-754 machine, and
 * the batch forms are written so that the compiler can vectorise them (the
 * wave sums in the RK4 right-hand side and the sea-surface mesh live on them).
 *
 * Accuracy: about 1 ulp for |x| < 1e6 (sin/cos), over the normal range (exp,
 * log), a few ulp for atan2; tests/test_detmath.c checks them against libm. */
#ifndef GS_DETMATH_H
#define GS_DETMATH_H

void gs_sincos(double x, double *s, double *c);
double gs_sin(double x);
double gs_cos(double x);
double gs_exp(double x);             /* x below -708 gives 0, above 709 gives +inf */
double gs_log(double x);             /* x > 0 and finite */
double gs_pow(double x, double y);   /* x > 0 */
double gs_atan2(double y, double x); /* as atan2 for finite arguments; (0, 0) gives 0 */

/* s[i], c[i] = sin, cos of x[i]; s or c may be NULL. */
void gs_sincos_batch(int n, const double *x, double *s, double *c);
void gs_exp_batch(int n, const double *x, double *out);

#endif
