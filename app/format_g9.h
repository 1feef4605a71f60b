/* format_g9: printf's "%.9g" for doubles, without printf's multi-precision
 * arithmetic: writing timeseries.csv spent more time formatting numbers than
 * the 200 s simulation spends in its own sampling. The result is the same
 * text as snprintf("%.9g") for every double: values whose rounding is too
 * close to call (near a tie), and zeros, infinities, NaN, and exponents
 * outside the fast range, are handed to snprintf itself. tests/test_format_g9.c
 * checks the two against each other. */
#ifndef GS_FORMAT_G9_H
#define GS_FORMAT_G9_H

/* Writes v as "%.9g" into buf (at least GS_G9_BUF bytes), NUL-terminated;
 * returns the length. */
#define GS_G9_BUF 32
int gs_format_g9(char *buf, double v);

#endif
