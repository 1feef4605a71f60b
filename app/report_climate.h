/* report_climate: `glidesim report --sweep DIR`, the climate page of a
 * finished scatter-diagram sweep (its climate.json and results.csv, as
 * `glidesim sweep` leaves them): the occurrence-weighted expectations over
 * the year and by month, the Hs x period table of speed, slack and tension
 * with each bin's occurrence, and the speed-map, slack-map, tension-map and
 * climate-months figures as SVG, PDF and PNG. Nothing is simulated. */
#ifndef GS_REPORT_CLIMATE_H
#define GS_REPORT_CLIMATE_H

#include <stdio.h>

/* Writes the page into out (a run folder: written privately, swapped in
 * whole). Returns the exit status: 0, 1 (could not write), 2 (sweep_dir is
 * not a finished scatter sweep). */
int gs_report_climate(const char *sweep_dir, const char *out, int quiet);

/* s as HTML text (also inside an attribute's quotes): the report pages'. */
void gs_report_html_escape(FILE *f, const char *s);

#endif
