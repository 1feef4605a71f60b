/* output_csv: timeseries.csv, one row per output sample. The column list is
 * an interface (plot, report, users' scripts read it by name): the 21 core
 * columns in a fixed order, then the extra ones. Angles in degrees, yaw rates
 * in deg/s, everything else SI. */
#ifndef GS_OUTPUT_CSV_H
#define GS_OUTPUT_CSV_H

#include <stdio.h>

#include "../sim/record.h"

/* The header line, without the newline. */
extern const char GS_CSV_HEADER[];

/* Writes header and rows. Returns 0, or -1 if the stream reports an error. */
int gs_output_csv_write(FILE *f, const gs_record *rec);

#endif
