/* sweep_nc_check: see sweep_nc_check.h. The CSV is split by a reader of
 * its own (RFC 4180 quotes), not the program's. */
#define _POSIX_C_SOURCE 200809L
#include "sweep_nc_check.h"

#include <math.h>
#include <netcdf.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "cli_test_util.h"

#define NC_OK(call)                                                                                                    \
    do {                                                                                                               \
        int st_ = (call);                                                                                              \
        if (st_ != NC_NOERR) fail_msg("%s: %s", #call, nc_strerror(st_));                                              \
    } while (0)

/* One CSV record starting at *p: fields (malloc'd) into f, count returned. */
static int csv_fields(const char **p, char **f, int max)
{
    int n = 0;
    const char *s = *p;
    for (;;) {
        char *buf = malloc(strlen(s) + 1);
        size_t len = 0;
        if (*s == '"') {
            for (s++; *s; s++) {
                if (*s == '"' && s[1] == '"') {
                    buf[len++] = '"';
                    s++;
                } else if (*s == '"') {
                    s++;
                    break;
                } else {
                    buf[len++] = *s;
                }
            }
        } else {
            while (*s && *s != ',' && *s != '\n') buf[len++] = *s++;
        }
        buf[len] = '\0';
        if (n < max)
            f[n++] = buf;
        else
            free(buf);
        if (*s == ',') {
            s++;
            continue;
        }
        if (*s == '\n') s++;
        break;
    }
    *p = s;
    return n;
}

static char *text_att(int ncid, int varid, const char *name)
{
    size_t len;
    if (nc_inq_attlen(ncid, varid, name, &len) != NC_NOERR) return NULL;
    char *s = calloc(len + 1, 1);
    NC_OK(nc_get_att_text(ncid, varid, name, s));
    return s;
}

void sweep_nc_units(const char *dir, const char *name, char *buf, int size)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/results.nc", dir);
    int ncid, varid;
    NC_OK(nc_open(path, NC_NOWRITE, &ncid));
    NC_OK(nc_inq_varid(ncid, name, &varid));
    char *u = text_att(ncid, varid, "units");
    snprintf(buf, (size_t)size, "%s", u ? u : "");
    free(u);
    nc_close(ncid);
}

static void check_cell(int ncid, int varid, const char *name, size_t row, const char *cell)
{
    nc_type type;
    NC_OK(nc_inq_vartype(ncid, varid, &type));
    char got[64];
    size_t at[1] = {row};
    if (type == NC_DOUBLE) {
        double v;
        NC_OK(nc_get_var1_double(ncid, varid, at, &v));
        got[0] = '\0';
        if (isfinite(v)) snprintf(got, sizeof got, "%.10g", v);
        if (!strcmp(got, "-0")) snprintf(got, sizeof got, "0");
        if (strcmp(got, cell)) fail_msg("results.nc %s[%zu] = '%s', results.csv '%s'", name, row, got, cell);
    } else if (type == NC_UINT64) {
        unsigned long long v;
        NC_OK(nc_get_var1_ulonglong(ncid, varid, at, &v));
        snprintf(got, sizeof got, "%llu", v);
        if (strcmp(got, cell)) fail_msg("results.nc %s[%zu] = %s, results.csv %s", name, row, got, cell);
    } else if (type == NC_STRING) {
        char *s = NULL;
        NC_OK(nc_get_var1_string(ncid, varid, at, &s));
        if (strcmp(s, cell)) fail_msg("results.nc %s[%zu] = '%s', results.csv '%s'", name, row, s, cell);
        nc_free_string(1, &s);
    } else {
        fail_msg("results.nc %s: unexpected type %d", name, type);
    }
}

int sweep_nc_check(const char *dir)
{
    char path[1200];
    char *csv = cli_read_in(dir, "results.csv", NULL);
    assert_non_null(csv);
    snprintf(path, sizeof path, "%s/results.nc", dir);
    int ncid, dim;
    NC_OK(nc_open(path, NC_NOWRITE, &ncid));
    NC_OK(nc_inq_dimid(ncid, "case", &dim));
    size_t n;
    NC_OK(nc_inq_dimlen(ncid, dim, &n));

    const char *p = csv;
    char *head[128], *cells[128];
    int ncols = csv_fields(&p, head, 128);
    int *varid = calloc((size_t)ncols, sizeof *varid);
    for (int c = 0; c < ncols; c++) {
        if (nc_inq_varid(ncid, head[c], &varid[c]) != NC_NOERR) fail_msg("results.nc has no variable %s", head[c]);
        int nd, d0;
        NC_OK(nc_inq_varndims(ncid, varid[c], &nd));
        NC_OK(nc_inq_vardimid(ncid, varid[c], &d0));
        assert_int_equal(nd, 1);
        assert_int_equal(d0, dim);
        char *ln = text_att(ncid, varid[c], "long_name");
        if (!ln || !ln[0]) fail_msg("results.nc %s has no long_name", head[c]);
        free(ln);
    }
    int nvars;
    NC_OK(nc_inq_nvars(ncid, &nvars));
    assert_int_equal(nvars, ncols); /* nothing more, nothing less */
    size_t rows = 0;
    while (*p) {
        int k = csv_fields(&p, cells, 128);
        assert_int_equal(k, ncols);
        for (int c = 0; c < ncols; c++) {
            check_cell(ncid, varid[c], head[c], rows, cells[c]);
            free(cells[c]);
        }
        rows++;
    }
    assert_int_equal(rows, n);

    char *conv = text_att(ncid, NC_GLOBAL, "Conventions"), *ver = text_att(ncid, NC_GLOBAL, "glidesim_version");
    char *sweep = text_att(ncid, NC_GLOBAL, "sweep_file"), *resolved = text_att(ncid, NC_GLOBAL, "sweep_resolved");
    char *want = cli_read_in(dir, "sweep.yaml", NULL);
    assert_non_null(conv);
    assert_string_equal(conv, "CF-1.10");
    assert_non_null(ver);
    assert_string_equal(ver, GLIDESIM_VERSION);
    assert_non_null(sweep);
    assert_string_equal(sweep, want);
    assert_non_null(resolved);
    assert_non_null(strstr(resolved, "\"seeds\":"));
    free(conv);
    free(ver);
    free(sweep);
    free(resolved);
    free(want);
    for (int c = 0; c < ncols; c++) free(head[c]);
    free(varid);
    nc_close(ncid);
    free(csv);
    return (int)rows;
}
