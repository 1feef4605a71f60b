/* progress: how far a long job is, on stderr. On a terminal a bar redrawn in
 * place with done/total, rate and time left; otherwise (logs, CI) a plain
 * line every few seconds; nothing with quiet. The renderer and the report
 * reuse it, so it counts "units" (simulated seconds, frames ...). */
#ifndef GS_PROGRESS_H
#define GS_PROGRESS_H

#include <stdio.h>

typedef struct gs_progress_desc {
    const char *label;    /* "run turning_B" */
    const char *unit;     /* "s" (simulated), "frames"; NULL -> "" */
    double total;         /* units when finished */
    int quiet;            /* 1: print nothing */
    FILE *stream;         /* NULL -> stderr */
    double line_period_s; /* plain mode: wall seconds between lines; 0 -> 5 */
    int force_plain;      /* 1: plain lines even on a terminal (tests) */
} gs_progress_desc;

typedef struct gs_progress {
    gs_progress_desc desc;
    int tty;
    double start_wall_s;
    double last_print_wall_s;
    double done;
    int printed;
} gs_progress;

gs_progress gs_progress_make(const gs_progress_desc *desc);
/* done units so far; prints when due (terminal: at most ~10 times a second). */
void gs_progress_update(gs_progress *p, double done);
/* Final line ("done in 12.3 s"); ok = 0 ends the bar without claiming success. */
void gs_progress_finish(gs_progress *p, int ok);

/* "1m05s", "3.2s", "2h01m" into buf. */
void gs_progress_format_duration(double seconds, char *buf, size_t size);

#endif
