/* error: the one error report used across glidesim. A failing call fills it
 * with what went wrong and, where it is known, the file, line and key (the
 * scene key path, e.g. "sea.hs_m") it concerns; the program prints it and
 * exits with status 2 (bad input) or 1 (a run that failed). */
#ifndef GS_ERROR_H
#define GS_ERROR_H

typedef enum gs_error_kind {
    GS_ERR_NONE = 0,
    GS_ERR_INPUT,    /* bad scene, file or command line: exit status 2 */
    GS_ERR_DIVERGED, /* numerical blow-up during a run */
    GS_ERR_IO,       /* cannot write an output */
    GS_ERR_INTERNAL
} gs_error_kind;

typedef struct gs_error {
    gs_error_kind kind;
    char file[512]; /* "" when not about a file */
    int line;       /* 0 when unknown */
    char key[128];  /* "" when not about a key */
    char message[512];
} gs_error;

#if defined(__GNUC__)
#define GS_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define GS_PRINTF(a, b)
#endif

/* Fills err (may be NULL) and returns -1, so callers can `return gs_error_set(...)`. */
int gs_error_set(gs_error *err, gs_error_kind kind, const char *file, int line, const char *key, const char *fmt, ...)
    GS_PRINTF(6, 7);
/* "file:line: key: message" with the parts that are known. */
void gs_error_format(const gs_error *err, char *buf, int size);

#endif
