/* rao_data: reading a WAMIT .3 exciting-force file; see rao_data.h. Each
 * record is "PER BETA I Mod Pha Re Im" on one line, whitespace separated. */
#include "rao_data.h"

#include "data_file.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int grow(gs_rao_data *d, int cap)
{
    double **darr[] = {&d->period_s, &d->heading_deg, &d->re, &d->im};
    for (size_t i = 0; i < 4; i++) {
        double *p = realloc(*darr[i], (size_t)cap * sizeof(double));
        if (!p) return -1;
        *darr[i] = p;
    }
    int *m = realloc(d->mode, (size_t)cap * sizeof(int));
    if (!m) return -1;
    d->mode = m;
    return 0;
}

static int bad(gs_rao_data *d, const char *path, int line, FILE *f, gs_error *err, const char *msg)
{
    fclose(f);
    gs_rao_data_free(d);
    return gs_error_set(err, GS_ERR_INPUT, path, line, "sea.rao_file", "%s", msg);
}

int gs_rao_data_load_wamit(gs_rao_data *d, const char *path, double ulen_m, gs_error *err)
{
    memset(d, 0, sizeof *d);
    snprintf(d->path, sizeof d->path, "%s", path);
    d->ulen_m = ulen_m > 0.0 ? ulen_m : 1.0;
    FILE *f = gs_data_file_open(path, "sea.rao_file", err);
    if (!f) return -1;
    char line[1024];
    int lineno = 0, cap = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        /* A longer line would be read in pieces, each counted as a line. */
        if (!strchr(line, '\n') && !feof(f)) return bad(d, path, lineno, f, err, "line longer than 1023 characters");
        char *s = line;
        while (*s == ' ' || *s == '\t') s++;
        if (*s == '\0' || *s == '\n' || *s == '\r') continue;
        double v[7];
        int k = 0;
        char *end;
        for (; k < 7; k++) {
            v[k] = strtod(s, &end);
            if (end == s) break;
            s = end;
        }
        while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') s++;
        if (k != 7 || *s) return bad(d, path, lineno, f, err, "expected 7 numbers: PER BETA I Mod Pha Re Im");
        for (k = 0; k < 7; k++)
            if (!isfinite(v[k])) return bad(d, path, lineno, f, err, "non-finite number");
        if (v[2] != floor(v[2]) || v[2] < 1 || v[2] > 6)
            return bad(d, path, lineno, f, err, "mode I must be an integer 1..6");
        if (d->n == cap) {
            cap = cap ? 2 * cap : 256;
            if (grow(d, cap)) return bad(d, path, lineno, f, err, "out of memory");
        }
        d->period_s[d->n] = v[0];
        d->heading_deg[d->n] = v[1];
        d->mode[d->n] = (int)v[2];
        d->re[d->n] = v[5];
        d->im[d->n] = v[6];
        d->n++;
    }
    fclose(f);
    if (d->n == 0) {
        gs_rao_data_free(d);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, "sea.rao_file", "no records");
    }
    return 0;
}

void gs_rao_data_free(gs_rao_data *d)
{
    free(d->period_s);
    free(d->heading_deg);
    free(d->mode);
    free(d->re);
    free(d->im);
    d->period_s = d->heading_deg = d->re = d->im = NULL;
    d->mode = NULL;
    d->n = 0;
}
