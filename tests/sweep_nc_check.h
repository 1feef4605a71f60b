/* sweep_nc_check: reads a sweep folder's results.nc with netCDF-C and
 * checks it against its results.csv, cell by cell (for test_cli_sweep). */
#ifndef GS_SWEEP_NC_CHECK_H
#define GS_SWEEP_NC_CHECK_H

/* Fails the running cmocka test at the first difference: a column of
 * results.csv with no variable of that name on dimension `case`, a
 * variable without long_name, a number whose %.10g text (empty for NaN)
 * is not the CSV cell, a string that differs, or a global attribute
 * (Conventions CF-1.10, glidesim_version, sweep_file the folder's
 * sweep.yaml) that is missing or wrong. Returns the number of rows. */
int sweep_nc_check(const char *dir);

/* The text attribute units of variable name, "" when it has none. */
void sweep_nc_units(const char *dir, const char *name, char *buf, int size);

#endif
