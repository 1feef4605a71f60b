/* output_nc_table: see output_nc_table.h. The variables are small (one
 * value per case), so they stay contiguous and uncompressed: chunking
 * would only add index structures. */
#include "output_nc_table.h"

#include <math.h>
#include <netcdf.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int nc_fail(const char *path, int status, const char *what, gs_error *err)
{
    return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "netCDF: %s: %s", what, nc_strerror(status));
}

#define TRY(call, what)                                                                                                \
    do {                                                                                                               \
        int st_ = (call);                                                                                              \
        if (st_ != NC_NOERR) return nc_fail(path, st_, what, err);                                                     \
    } while (0)

static int put_text(int ncid, int varid, const char *name, const char *value, const char *path, gs_error *err)
{
    TRY(nc_put_att_text(ncid, varid, name, strlen(value), value), name);
    return 0;
}

static int define(int ncid, const gs_nc_table *t, int *varids, const char *path, gs_error *err)
{
    int dim;
    TRY(nc_def_dim(ncid, t->dim, t->n, &dim), t->dim);
    for (int c = 0; c < t->ncols; c++) {
        const gs_nc_col *col = &t->cols[c];
        nc_type type = col->kind == GS_NC_COL_DOUBLE   ? NC_DOUBLE
                       : col->kind == GS_NC_COL_UINT64 ? NC_UINT64
                                                       : NC_STRING;
        TRY(nc_def_var(ncid, col->name, type, 1, &dim, &varids[c]), col->name);
        if (col->kind == GS_NC_COL_DOUBLE) {
            double fill = NAN; /* what pandas and xarray take for missing anyway */
            TRY(nc_def_var_fill(ncid, varids[c], 0, &fill), col->name);
        }
        if (col->units && put_text(ncid, varids[c], "units", col->units, path, err)) return -1;
        if (col->long_name && put_text(ncid, varids[c], "long_name", col->long_name, path, err)) return -1;
    }
    for (int a = 0; a < t->nattrs; a++) {
        const gs_nc_attr *at = &t->attrs[a];
        if (at->text) {
            if (put_text(ncid, NC_GLOBAL, at->name, at->text, path, err)) return -1;
        } else {
            unsigned long long u = at->u;
            TRY(nc_put_att_ulonglong(ncid, NC_GLOBAL, at->name, NC_UINT64, 1, &u), at->name);
        }
    }
    return 0;
}

static int write_vars(int ncid, const gs_nc_table *t, int *varids, const char *path, gs_error *err)
{
    if (define(ncid, t, varids, path, err)) return -1;
    TRY(nc_enddef(ncid), "enddef");
    for (int c = 0; c < t->ncols; c++) {
        const gs_nc_col *col = &t->cols[c];
        int st = col->kind == GS_NC_COL_DOUBLE ? nc_put_var_double(ncid, varids[c], col->d)
                 : col->kind == GS_NC_COL_UINT64
                     ? nc_put_var_ulonglong(ncid, varids[c], (const unsigned long long *)col->u)
                     : nc_put_var_string(ncid, varids[c], (const char **)col->s);
        if (st != NC_NOERR) return nc_fail(path, st, col->name, err);
    }
    return 0;
}

static int write_all(int ncid, const gs_nc_table *t, const char *path, gs_error *err)
{
    int *varids = calloc((size_t)t->ncols + 1, sizeof *varids);
    if (!varids) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "out of memory");
    int rc = write_vars(ncid, t, varids, path, err);
    free(varids);
    return rc;
}

int gs_output_nc_table_write(const char *path, const gs_nc_table *t, gs_error *err)
{
    if (t->n == 0) return gs_error_set(err, GS_ERR_INTERNAL, path, 0, NULL, "an empty table");
    int ncid;
    int st = nc_create(path, NC_CLOBBER | NC_NETCDF4, &ncid);
    if (st != NC_NOERR) return nc_fail(path, st, "cannot create", err);
    int rc = write_all(ncid, t, path, err);
    st = nc_close(ncid);
    if (rc == 0 && st != NC_NOERR) rc = nc_fail(path, st, "close", err);
    if (rc) unlink(path);
    return rc;
}
