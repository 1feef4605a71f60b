/* polar: evaluation, checking and CSV loading of a lift/drag polar; see polar.h. */
#include "polar.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "data_file.h"

void gs_polar_eval(const gs_polar *p, double alpha, double *cl, double *cd)
{
    double sign = 1.0;
    alpha = remainder(alpha, 2.0 * GS_PI); /* (-pi, pi] up to the tie */
    if (alpha < 0.0) {
        alpha = -alpha;
        sign = -1.0;
    }
    int n = p->n;
    if (alpha >= p->alpha_rad[n - 1]) {
        *cl = sign * p->cl[n - 1];
        *cd = p->cd[n - 1];
        return;
    }
    int lo = 0, hi = n - 1; /* binary search: alpha_rad[lo] <= alpha < alpha_rad[hi] */
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (p->alpha_rad[mid] <= alpha)
            lo = mid;
        else
            hi = mid;
    }
    double f = (alpha - p->alpha_rad[lo]) / (p->alpha_rad[hi] - p->alpha_rad[lo]);
    *cl = sign * (p->cl[lo] + f * (p->cl[hi] - p->cl[lo]));
    *cd = p->cd[lo] + f * (p->cd[hi] - p->cd[lo]);
}

int gs_polar_check(const gs_polar *p, const char *what, gs_error *err)
{
    if (p->n < 2 || p->n > GS_POLAR_MAX)
        return gs_error_set(err, GS_ERR_INPUT, what, 0, NULL, "polar needs 2..%d rows, has %d", GS_POLAR_MAX, p->n);
    if (fabs(p->alpha_rad[0]) > 1e-12)
        return gs_error_set(err, GS_ERR_INPUT, what, 0, NULL, "polar must start at alpha = 0 deg");
    if (fabs(p->alpha_rad[p->n - 1] - GS_PI) > 1e-9)
        return gs_error_set(err, GS_ERR_INPUT, what, 0, NULL, "polar must end at alpha = 180 deg");
    for (int i = 0; i < p->n; i++) {
        if (!isfinite(p->cl[i]) || !isfinite(p->cd[i]) || p->cd[i] < 0.0)
            return gs_error_set(err, GS_ERR_INPUT, what, 0, NULL, "row %d: cl/cd must be finite, cd >= 0", i + 1);
        if (i > 0 && !(p->alpha_rad[i] > p->alpha_rad[i - 1]))
            return gs_error_set(err, GS_ERR_INPUT, what, 0, NULL, "row %d: alpha must increase", i + 1);
    }
    return 0;
}

/* One data line "alpha_deg,cl,cd" -> 0, or -1 if it is not three numbers. */
static int parse_row(const char *line, double v[3])
{
    const char *s = line;
    for (int k = 0; k < 3; k++) {
        char *end;
        v[k] = strtod(s, &end);
        if (end == s) return -1;
        s = end;
        while (*s == ' ' || *s == '\t') s++;
        if (k < 2) {
            if (*s != ',') return -1;
            s++;
        }
    }
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') s++;
    return *s ? -1 : 0;
}

int gs_polar_load_csv(gs_polar *p, const char *path, gs_error *err)
{
    FILE *f = gs_data_file_open(path, NULL, err);
    if (!f) return -1;
    memset(p, 0, sizeof *p);
    char line[512];
    int lineno = 0, header = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        /* A longer line would be read in pieces, each counted as a line. */
        if (!strchr(line, '\n') && !feof(f)) {
            fclose(f);
            return gs_error_set(err, GS_ERR_INPUT, path, lineno, NULL, "line longer than %d characters",
                                (int)sizeof line - 1);
        }
        const char *s = line;
        while (*s == ' ' || *s == '\t') s++;
        if (*s == '#' || *s == '\n' || *s == '\r' || *s == '\0') continue;
        if (!header) {
            if (strncmp(s, "alpha_deg,cl,cd", 15)) {
                fclose(f);
                return gs_error_set(err, GS_ERR_INPUT, path, lineno, NULL, "header must be 'alpha_deg,cl,cd'");
            }
            header = 1;
            continue;
        }
        double v[3];
        if (parse_row(s, v) || !isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2])) {
            fclose(f);
            return gs_error_set(err, GS_ERR_INPUT, path, lineno, NULL,
                                "expected three finite numbers 'alpha_deg,cl,cd'");
        }
        if (p->n == GS_POLAR_MAX) {
            fclose(f);
            return gs_error_set(err, GS_ERR_INPUT, path, lineno, NULL, "more than %d rows", GS_POLAR_MAX);
        }
        p->alpha_rad[p->n] = v[0] * GS_DEG;
        p->cl[p->n] = v[1];
        p->cd[p->n] = v[2];
        p->n++;
    }
    fclose(f);
    if (!header) return gs_error_set(err, GS_ERR_INPUT, path, lineno, NULL, "no 'alpha_deg,cl,cd' header");
    return gs_polar_check(p, path, err);
}
