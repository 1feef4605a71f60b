/* report_climate: see report_climate.h. The tables come from climate.json
 * (the numbers `glidesim sweep` printed), the figures from the sweep
 * figures (plot/sweep_figures.h) drawn from the same folder. */
#define _POSIX_C_SOURCE 200809L
#include "report_climate.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "cli_common.h"
#include "interrupt.h"
#include "json_read.h"
#include "../sweep/sweep_results.h"
#include "run_dir.h"
#include "sweep_dir.h"
#include "sweep_figures.h"

typedef struct climate_fig {
    const char *file;
    gs_sweep_figure figure;
    const char *caption;
} climate_fig;

static const climate_fig FIGS[] = {
    {"speed_map", GS_SWEEP_FIG_SPEED_MAP,
     "Mean SG surge speed per Hs &times; peak-period bin (mean over the bin's seeds) and the bin's occurrence."},
    {"slack_map", GS_SWEEP_FIG_SLACK_MAP, "Slack: the share of the integration steps with a slack umbilical, per bin."},
    {"tension_map", GS_SWEEP_FIG_TENSION_MAP,
     "The runs' maximum umbilical tension per bin (the snap loads), mean over the seeds."},
    {"climate_months", GS_SWEEP_FIG_MONTHS,
     "Expected SG speed per month: each bin weighted by the month's occurrence of its Hs band."},
};
#define N_FIGS ((int)(sizeof FIGS / sizeof FIGS[0]))

static void cell(FILE *f, const char *fmt, double v)
{
    if (isfinite(v))
        fprintf(f, fmt, v);
    else
        fprintf(f, "<td>&ndash;</td>");
}

static void summary_table(FILE *f, const gs_json *cj)
{
    double thr = gs_json_get_number(cj, "speed_threshold_m_s", NAN);
    fprintf(f, "<h2>Over the year</h2>\n<table>\n<tr><th class=\"l\">quantity</th><th>value</th></tr>\n");
    fprintf(f, "<tr><td class=\"l\">expected SG surge speed</td>");
    cell(f, "<td>%.3f m/s</td>", gs_json_get_number(cj, "expected_sg_speed_m_s", NAN));
    fprintf(f, "</tr>\n<tr><td class=\"l\">P(run-mean SG speed &lt; %.2f m/s)</td>", thr);
    cell(f, "<td>%.1f %%</td>", 100 * gs_json_get_number(cj, "probability_sg_speed_below_threshold", NAN));
    fprintf(f, "</tr>\n<tr><td class=\"l\">expected slack fraction</td>");
    cell(f, "<td>%.1f %%</td>", 100 * gs_json_get_number(cj, "expected_slack_fraction", NAN));
    fprintf(f, "</tr>\n<tr><td class=\"l\">expected maximum tension of a run</td>");
    cell(f, "<td>%.2f kN</td>", 1e-3 * gs_json_get_number(cj, "expected_tension_max_n", NAN));
    fprintf(f, "</tr>\n<tr><td class=\"l\">snap loads per day</td>");
    cell(f, "<td>%.0f</td>", gs_json_get_number(cj, "snap_loads_per_day", NAN));
    fprintf(f, "</tr>\n<tr><td class=\"l\">annual fatigue damage (Miner, no design factor)</td>");
    cell(f, "<td>%.3g</td>", gs_json_get_number(cj, "annual_fatigue_damage", NAN));
    fprintf(f, "</tr>\n<tr><td class=\"l\">occurrence weight covered by finished cases</td>");
    cell(f, "<td>%.1f %%</td>", 100 * gs_json_get_number(cj, "weight_covered", NAN));
    fprintf(f, "</tr>\n</table>\n");
}

/* Distinct [lo, hi] pairs of one bin key, sorted: the rows or columns. */
static int edges(const gs_json *bins, const char *key, double (*out)[2])
{
    int n = 0;
    for (int i = 0; i < bins->n; i++) {
        const gs_json *e = gs_json_get(&bins->items[i], key);
        if (e && e->type == GS_JSON_ARRAY && e->n == 2)
            n = gs_sweep_edges_insert(out, n, e->items[0].number, e->items[1].number);
    }
    return n;
}

static const gs_json *find_bin(const gs_json *bins, const double hs[2], const double tp[2])
{
    for (int i = 0; i < bins->n; i++) {
        const gs_json *b = &bins->items[i], *h = gs_json_get(b, "hs_m"), *t = gs_json_get(b, "period_s");
        if (h && t && h->n == 2 && t->n == 2 && h->items[0].number == hs[0] && h->items[1].number == hs[1] &&
            t->items[0].number == tp[0] && t->items[1].number == tp[1])
            return b;
    }
    return NULL;
}

static void bin_table(FILE *f, const gs_json *bins)
{
    double(*rows)[2] = calloc((size_t)bins->n + 1, sizeof *rows);
    double(*cols)[2] = calloc((size_t)bins->n + 1, sizeof *cols);
    if (!rows || !cols) abort();
    int nr = edges(bins, "hs_m", rows), nc = edges(bins, "period_s", cols);
    fprintf(f, "<h2>Per sea state</h2>\n<p class=\"note\">Each cell: mean SG surge speed (m/s) &plusmn; the "
               "standard deviation between the bin's seeds; slack (%% of steps); maximum tension (kN); "
               "and, in grey, the bin's occurrence. &ndash;: no such bin; failed: no finished case.</p>\n");
    fprintf(f, "<table>\n<tr><th class=\"l\">H<sub>s</sub> (m) \\ T<sub>p</sub> (s)</th>");
    for (int k = 0; k < nc; k++) fprintf(f, "<th>%g&ndash;%g</th>", cols[k][0], cols[k][1]);
    fprintf(f, "</tr>\n");
    for (int r = 0; r < nr; r++) {
        fprintf(f, "<tr><th class=\"l\">%g&ndash;%g</th>", rows[r][0], rows[r][1]);
        for (int k = 0; k < nc; k++) {
            const gs_json *b = find_bin(bins, rows[r], cols[k]);
            if (!b) {
                fprintf(f, "<td>&ndash;</td>");
                continue;
            }
            double u = gs_json_get_number(b, "sg_speed_mean_m_s", NAN);
            double wt = 100 * gs_json_get_number(b, "weight", NAN);
            if (!isfinite(u)) {
                fprintf(f, "<td>failed<br><span class=\"paper\">%.2f %%</span></td>", wt);
                continue;
            }
            fprintf(f,
                    "<td><b>%.3f</b> &plusmn; %.3f<br>%.1f %% slack<br>%.2f kN<br><span class=\"paper\">%.2f "
                    "%%</span></td>",
                    u, gs_json_get_number(b, "sg_speed_seed_std_m_s", NAN),
                    100 * gs_json_get_number(b, "slack_fraction", NAN),
                    1e-3 * gs_json_get_number(b, "tension_max_n", NAN), wt);
        }
        fprintf(f, "</tr>\n");
    }
    fprintf(f, "</table>\n");
    free(rows);
    free(cols);
}

static void month_table(FILE *f, const gs_json *cj)
{
    const gs_json *bm = gs_json_get(cj, "by_month");
    if (!bm || bm->type != GS_JSON_OBJECT) return;
    double thr = gs_json_get_number(cj, "speed_threshold_m_s", NAN);
    fprintf(f,
            "<h2>By month</h2>\n<table>\n<tr><th class=\"l\">month</th><th>expected SG speed (m/s)</th>"
            "<th>P(speed &lt; %.2f m/s)</th><th>expected slack</th></tr>\n",
            thr);
    for (int m = 0; m < bm->n; m++) {
        const gs_json *v = &bm->items[m];
        /* "january" -> "January" */
        fprintf(f, "<tr><td class=\"l\">%c%s</td>", toupper((unsigned char)bm->keys[m][0]),
                bm->keys[m][0] ? bm->keys[m] + 1 : "");
        cell(f, "<td>%.3f</td>", gs_json_get_number(v, "expected_sg_speed_m_s", NAN));
        cell(f, "<td>%.1f %%</td>", 100 * gs_json_get_number(v, "probability_sg_speed_below_threshold", NAN));
        cell(f, "<td>%.1f %%</td>", 100 * gs_json_get_number(v, "expected_slack_fraction", NAN));
        fprintf(f, "</tr>\n");
    }
    fprintf(f, "</table>\n");
}

void gs_report_html_escape(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '<')
            fputs("&lt;", f);
        else if (*s == '>')
            fputs("&gt;", f);
        else if (*s == '&')
            fputs("&amp;", f);
        else if (*s == '"')
            fputs("&quot;", f);
        else
            fputc(*s, f);
    }
}

static int write_page(const char *out, const char *sweep_dir, const gs_json *cj, int has_months, gs_error *err)
{
    char path[1600];
    snprintf(path, sizeof path, "%s/index.html", out);
    gs_atomic_file af;
    if (gs_atomic_open(&af, path, err)) return -1;
    FILE *f = af.f;
    const gs_json *name = gs_json_get(cj, "sweep");
    const char *sweep = name && name->type == GS_JSON_STRING ? name->string : "";
    fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>glidesim climate: ");
    gs_report_html_escape(f, sweep);
    fprintf(f, "</title>\n<style>\nbody{font-family:'DejaVu Sans',sans-serif;max-width:60em;margin:2em auto;"
               "padding:0 1em;color:#222;line-height:1.45}\nh1{font-size:1.6em}h2{font-size:1.25em;margin-top:2em;"
               "border-bottom:1px solid #ccc}\nfigure{margin:1.5em 0}figure img{width:100%%;height:auto;border:1px "
               "solid #eee}\nfigcaption{font-size:.9em}\ntable{border-collapse:collapse;font-size:.85em;margin:1em 0}\n"
               "th,td{border:1px solid #ccc;padding:.25em .5em;text-align:right}th{background:#f4f4f4}\n"
               "td.l,th.l{text-align:left}.paper{color:#777}.note{font-size:.9em;color:#444}\n</style>\n</head>\n"
               "<body>\n<h1>glidesim climate: ");
    gs_report_html_escape(f, sweep);
    fprintf(f, "</h1>\n<p>The occurrence-weighted results of the scatter-diagram sweep in <code>");
    gs_report_html_escape(f, sweep_dir);
    fprintf(f,
            "</code> (%.0f bins, %.0f cases finished, %.0f failed), drawn by glidesim %s. Each bin is run at "
            "its point for each seed; a bin's value is the mean over its seeds, and the expectations weight "
            "the bins by their occurrence (docs/sweeps.md). The probability is that of a sea state whose "
            "run-mean speed is below the threshold, not of an instantaneous speed. Data: "
            "<a href=\"data/climate.json\">climate.json</a>, <a href=\"data/results.csv\">results.csv</a> "
            "(one row per case); figures as SVG, PDF and PNG in <code>figures/</code>.</p>\n",
            gs_json_get_number(cj, "bins", NAN), gs_json_get_number(cj, "cases_ok", NAN),
            gs_json_get_number(cj, "cases_failed", NAN), GLIDESIM_VERSION);
    summary_table(f, cj);
    const gs_json *bins = gs_json_get(cj, "by_bin");
    bin_table(f, bins);
    month_table(f, cj);
    fprintf(f, "<h2>Figures</h2>\n");
    for (int i = 0; i < N_FIGS; i++) {
        if (FIGS[i].figure == GS_SWEEP_FIG_MONTHS && !has_months) continue;
        fprintf(f,
                "<figure id=\"%s\"><img src=\"figures/%s.png\" alt=\"%s\"><figcaption>%s [<a "
                "href=\"figures/%s.svg\">SVG</a> <a href=\"figures/%s.pdf\">PDF</a>]</figcaption></figure>\n",
                FIGS[i].file, FIGS[i].file, FIGS[i].file, FIGS[i].caption, FIGS[i].file, FIGS[i].file);
    }
    fprintf(f, "</body>\n</html>\n");
    if (ferror(f)) {
        gs_atomic_abort(&af);
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "write error");
    }
    return gs_atomic_commit(&af, err);
}

static int copy_in(const char *from_dir, const char *name, const char *to_dir, gs_error *err)
{
    char from[1400], to[1700];
    snprintf(from, sizeof from, "%s/%s", from_dir, name);
    snprintf(to, sizeof to, "%s/%s", to_dir, name);
    size_t len;
    char *text = gs_sweep_read_text(from, &len);
    if (!text) return gs_error_set(err, GS_ERR_INPUT, from, 0, NULL, "cannot read (is this a finished sweep folder?)");
    int rc = gs_sweep_write_text(to, text, len, err);
    free(text);
    return rc;
}

static int write_all(const char *out, const char *sweep_dir, const gs_json *cj, gs_error *err)
{
    char dir[1500];
    snprintf(dir, sizeof dir, "%s/figures", out);
    if (gs_make_dirs(dir, err)) return -1;
    snprintf(dir, sizeof dir, "%s/data", out);
    if (gs_make_dirs(dir, err) || copy_in(sweep_dir, "climate.json", dir, err) ||
        copy_in(sweep_dir, "results.csv", dir, err))
        return -1;
    const gs_json *bm = gs_json_get(cj, "by_month");
    int has_months = bm && bm->type == GS_JSON_OBJECT;
    static const char *const EXTS[3] = {"svg", "pdf", "png"};
    for (int i = 0; i < N_FIGS; i++) {
        if (FIGS[i].figure == GS_SWEEP_FIG_MONTHS && !has_months) continue;
        if (gs_interrupted()) return -1; /* SIGINT/SIGTERM: stop before the next figure */
        gs_sweep_plot_desc d = {.figure = FIGS[i].figure, .dir = sweep_dir};
        for (int e = 0; e < 3; e++) {
            char path[1700];
            snprintf(path, sizeof path, "%s/figures/%s.%s", out, FIGS[i].file, EXTS[e]);
            if (gs_sweep_plot_write(path, NULL, &d, err)) return -1;
        }
    }
    return write_page(out, sweep_dir, cj, has_months, err);
}

int gs_report_climate(const char *sweep_dir, const char *out, int quiet)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    char path[1200];
    snprintf(path, sizeof path, "%s/climate.json", sweep_dir);
    gs_json cj;
    if (gs_json_load(path, &cj, &err)) {
        fprintf(stderr,
                "glidesim: report --sweep: %s: cannot read: not a finished scatter-diagram sweep? "
                "(glidesim sweep writes climate.json when every case of a scatter sweep has run)\n",
                path);
        return 2;
    }
    const gs_json *bins = gs_json_get(&cj, "by_bin");
    if (!bins || bins->type != GS_JSON_ARRAY || bins->n == 0) {
        fprintf(stderr, "glidesim: report --sweep: %s: by_bin: no bins\n", path);
        gs_json_free(&cj);
        return 2;
    }
    int rc = 0;
    gs_interrupt_install(); /* first: a signal from now on leaves nothing behind */
    gs_run_dir *rd = gs_run_dir_open(out, "report", &err);
    if (!rd) {
        rc = -1;
    } else {
        char stage[1400];
        gs_run_dir_path(rd, "", stage, sizeof stage);
        stage[strlen(stage) - 1] = '\0'; /* no trailing '/' */
        rc = write_all(stage, sweep_dir, &cj, &err);
        if (rc)
            gs_run_dir_abort(rd);
        else
            rc = gs_run_dir_commit(rd, &err);
    }
    gs_json_free(&cj);
    if (rc && gs_interrupted()) {
        gs_interrupt_report(out, "the figures");
        return gs_interrupt_exit_status();
    }
    if (rc) {
        gs_cli_print_error(&err);
        return gs_cli_exit_status(&err);
    }
    if (!quiet) fprintf(stderr, "glidesim: wrote %s/index.html\n", out);
    return 0;
}
