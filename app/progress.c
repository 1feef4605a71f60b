/* progress: see progress.h. Wall time from CLOCK_MONOTONIC; it is only
 * displayed, never stored in any output (determinism). */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <math.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void gs_progress_format_duration(double s, char *buf, size_t size)
{
    if (!isfinite(s) || s < 0)
        snprintf(buf, size, "?");
    else if (s < 60)
        snprintf(buf, size, "%.1fs", s);
    else if (s < 3600)
        snprintf(buf, size, "%dm%02ds", (int)(s / 60), (int)fmod(s, 60));
    else if (s < 3600.0 * 1e6) /* (int) of the hours in range */
        snprintf(buf, size, "%dh%02dm", (int)(s / 3600), (int)fmod(s / 60, 60));
    else
        snprintf(buf, size, ">1e6h"); /* a rate near zero: the estimate means nothing */
}

gs_progress gs_progress_make(const gs_progress_desc *desc)
{
    gs_progress p;
    memset(&p, 0, sizeof p);
    p.desc = *desc;
    if (!p.desc.stream) p.desc.stream = stderr;
    if (!p.desc.unit) p.desc.unit = "";
    if (!p.desc.label) p.desc.label = "";
    if (!(p.desc.line_period_s > 0)) p.desc.line_period_s = 5.0;
    p.tty = !p.desc.force_plain && isatty(fileno(p.desc.stream));
    p.start_wall_s = wall_s();
    p.last_print_wall_s = p.start_wall_s;
    return p;
}

/* rate in units per wall second and the time left, from the average so far. */
static void rate_and_eta(const gs_progress *p, double now, double *rate, double *eta)
{
    double elapsed = now - p->start_wall_s;
    *rate = elapsed > 0 ? p->done / elapsed : 0;
    *eta = *rate > 0 ? (p->desc.total - p->done) / *rate : NAN;
}

static void print_bar(gs_progress *p, double now)
{
    double frac = p->desc.total > 0 ? p->done / p->desc.total : 0;
    if (frac > 1) frac = 1;
    if (frac < 0) frac = 0;
    char bar[31];
    int filled = (int)(frac * 30 + 0.5);
    for (int i = 0; i < 30; i++) bar[i] = i < filled ? '#' : '-';
    bar[30] = '\0';
    double rate, eta;
    rate_and_eta(p, now, &rate, &eta);
    char left[32];
    gs_progress_format_duration(eta, left, sizeof left);
    fprintf(p->desc.stream, "\r%s [%s] %.0f/%.0f %s  %.1f %s/s  %s left \x1b[K", p->desc.label, bar, p->done,
            p->desc.total, p->desc.unit, rate, p->desc.unit, left);
    fflush(p->desc.stream);
}

static void print_line(gs_progress *p, double now)
{
    double rate, eta;
    rate_and_eta(p, now, &rate, &eta);
    char left[32];
    gs_progress_format_duration(eta, left, sizeof left);
    fprintf(p->desc.stream, "%s: %.0f/%.0f %s (%.0f%%), %.1f %s/s, %s left\n", p->desc.label, p->done, p->desc.total,
            p->desc.unit, p->desc.total > 0 ? 100.0 * p->done / p->desc.total : 0.0, rate, p->desc.unit, left);
    fflush(p->desc.stream);
}

void gs_progress_update(gs_progress *p, double done)
{
    p->done = done;
    if (p->desc.quiet) return;
    double now = wall_s();
    double period = p->tty ? 0.1 : p->desc.line_period_s;
    if (now - p->last_print_wall_s < period) return;
    p->last_print_wall_s = now;
    p->printed = 1;
    if (p->tty)
        print_bar(p, now);
    else
        print_line(p, now);
}

void gs_progress_finish(gs_progress *p, int ok)
{
    if (p->desc.quiet) return;
    double now = wall_s();
    char took[32];
    gs_progress_format_duration(now - p->start_wall_s, took, sizeof took);
    if (p->tty) {
        if (ok) p->done = p->desc.total;
        print_bar(p, now);
        fputc('\n', p->desc.stream);
    }
    if (ok)
        fprintf(p->desc.stream, "%s: done, %.0f %s in %s\n", p->desc.label, p->desc.total, p->desc.unit, took);
    else
        fprintf(p->desc.stream, "%s: stopped at %.0f/%.0f %s after %s\n", p->desc.label, p->done, p->desc.total,
                p->desc.unit, took);
    fflush(p->desc.stream);
}
