/* sweep_results: see sweep_results.h. summary.json and case.json are read
 * with jansson; numbers are printed with %.10g, so the same summaries always
 * give the same table bytes. */
#define _POSIX_C_SOURCE 200809L
#include "sweep_results.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../scene/json_write.h"

const gs_sweep_column GS_SWEEP_COLUMNS[] = {
    {"hs_realised_m", "hs_realised_m", 0, "m",
     "significant wave height realised by the run: 4 standard deviations of the elevation at the origin"},
    {"sg_speed_mean_m_s", "sg_speed_mean_m_s", 0, "m s-1", "mean surge speed of the submerged glider over the run"},
    {"sg_speed_std_m_s", "sg_speed_std_m_s", 0, "m s-1", "standard deviation of the glider's surge speed over the run"},
    {"sf_speed_mean_m_s", "sf_speed_mean_m_s", 0, "m s-1", "mean surge speed of the surface float over the run"},
    {"heading_mae_deg", "heading.sg_mae_deg", 0, "degree",
     "mean absolute heading error of the glider under heading control (missing without it)"},
    {"slack_fraction", "umbilical.slack_fraction", 0, "1", "fraction of the integration steps with a slack umbilical"},
    {"tension_mean_n", "umbilical.tension_mean_n", 0, "N", "mean umbilical tension, every step"},
    {"tension_max_n", "umbilical.tension_max_n", 0, "N", "largest umbilical tension, every step"},
    {"snap_count", "umbilical.snap_count", 1, "1",
     "snap loads: re-tensionings after slack peaking above twice the mean top tension"},
    {"fatigue_damage_per_hour", "umbilical.fatigue_damage_per_hour", 1, "h-1",
     "Miner's fatigue damage of the top tension per hour (T-N curve, no design factor)"},
};
const int GS_SWEEP_NCOLUMNS = (int)(sizeof GS_SWEEP_COLUMNS / sizeof GS_SWEEP_COLUMNS[0]);

enum { COL_SPEED = 1, COL_SLACK = 5, COL_TMAX = 7, COL_SNAPS = 8, COL_FATIGUE = 9 };

/* The number at a dotted path, NaN when absent, null or not a number. */
static double json_number_at(const json_t *root, const char *path)
{
    char buf[128];
    snprintf(buf, sizeof buf, "%s", path);
    const json_t *v = root;
    for (char *tok = strtok(buf, "."); tok && v; tok = strtok(NULL, ".")) v = json_object_get(v, tok);
    return v && json_is_number(v) ? json_number_value(v) : NAN;
}

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static int read_case(const gs_sweep_case *k, const char *dir, gs_sweep_outcome *o, int *has_column, gs_error *err)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/cases/%s/case.json", dir, k->id);
    o->wall_s = NAN;
    o->duration_s = NAN;
    for (int i = 0; i < GS_SWEEP_NCOLUMNS; i++) o->values[i] = NAN;
    if (!file_exists(path)) return 0; /* not run yet */
    json_error_t je;
    json_t *cj = json_load_file(path, 0, &je);
    if (!cj) return gs_error_set(err, GS_ERR_IO, path, je.line, NULL, "cannot read: %s", je.text);
    const char *status = json_string_value(json_object_get(cj, "status"));
    const char *msg = json_string_value(json_object_get(cj, "message"));
    const char *host = json_string_value(json_object_get(cj, "host"));
    o->wall_s = json_number_at(cj, "wall_s");
    snprintf(o->host, sizeof o->host, "%s", host ? host : "");
    int ok = status && !strcmp(status, "ok");
    if (!ok) {
        o->state = GS_CASE_FAILED;
        snprintf(o->message, sizeof o->message, "%s", msg ? msg : "failed (no message)");
        json_decref(cj);
        return 0;
    }
    json_decref(cj);
    snprintf(path, sizeof path, "%s/cases/%s/summary.json", dir, k->id);
    json_t *sj = json_load_file(path, 0, &je);
    if (!sj) return gs_error_set(err, GS_ERR_IO, path, je.line, NULL, "cannot read: %s", je.text);
    o->state = GS_CASE_OK;
    for (int i = 0; i < GS_SWEEP_NCOLUMNS; i++) {
        o->values[i] = json_number_at(sj, GS_SWEEP_COLUMNS[i].json_path);
        /* a key that is there (even null) makes its column */
        char buf[128];
        snprintf(buf, sizeof buf, "%s", GS_SWEEP_COLUMNS[i].json_path);
        const json_t *v = sj;
        for (char *tok = strtok(buf, "."); tok && v; tok = strtok(NULL, ".")) v = json_object_get(v, tok);
        if (v) has_column[i] = 1;
    }
    o->duration_s = json_number_at(sj, "scene.sim.duration_s");
    json_decref(sj);
    return 0;
}

int gs_sweep_outcomes_read(const gs_sweep_cases *c, const char *dir, gs_sweep_outcomes *out, gs_error *err)
{
    memset(out, 0, sizeof *out);
    out->n = c->n;
    out->o = calloc((size_t)c->n + 1, sizeof *out->o);
    out->has_column = calloc((size_t)GS_SWEEP_NCOLUMNS, sizeof *out->has_column);
    if (!out->o || !out->has_column) abort();
    for (int i = 0; i < c->n; i++) {
        out->o[i].values = calloc((size_t)GS_SWEEP_NCOLUMNS, sizeof *out->o[i].values);
        if (!out->o[i].values) abort();
        if (read_case(&c->cases[i], dir, &out->o[i], out->has_column, err)) {
            gs_sweep_outcomes_free(out);
            return -1;
        }
        if (out->o[i].state == GS_CASE_MISSING) {
            if (!out->missing) out->first_missing = c->cases[i].id;
            out->missing++;
        }
        if (out->o[i].state == GS_CASE_FAILED) out->failed++;
    }
    for (int i = 0; i < GS_SWEEP_NCOLUMNS; i++)
        if (!GS_SWEEP_COLUMNS[i].optional) out->has_column[i] = 1;
    return 0;
}

void gs_sweep_outcomes_free(gs_sweep_outcomes *o)
{
    for (int i = 0; o->o && i < o->n; i++) free(o->o[i].values);
    free(o->o);
    free(o->has_column);
    memset(o, 0, sizeof *o);
}

static void append_number(char **buf, size_t *len, size_t *cap, double v)
{
    char s[40] = "";
    if (isfinite(v)) snprintf(s, sizeof s, "%.10g", v);
    if (!strcmp(s, "-0")) snprintf(s, sizeof s, "0");
    gs_csv_append(buf, len, cap, ",");
    gs_csv_append(buf, len, cap, s);
}

/* case_id, varied keys, seed, weight: the first columns of both tables. */
static void append_case_head(char **buf, size_t *len, size_t *cap, const gs_sweep_cases *c, const gs_sweep_case *k)
{
    gs_csv_append(buf, len, cap, k->id);
    for (int v = 0; v < k->nvaried; v++) {
        gs_csv_append(buf, len, cap, ",");
        gs_csv_field(buf, len, cap, k->varied_values[v]);
    }
    char s[40];
    snprintf(s, sizeof s, ",%llu", (unsigned long long)k->seed);
    gs_csv_append(buf, len, cap, s);
    if (c->has_weight) append_number(buf, len, cap, k->weight);
}

static void append_header_head(char **buf, size_t *len, size_t *cap, const gs_sweep_cases *c)
{
    gs_csv_append(buf, len, cap, "case_id");
    for (int v = 0; v < c->nvaried; v++) {
        gs_csv_append(buf, len, cap, ",");
        gs_csv_field(buf, len, cap, c->varied_keys[v]);
    }
    gs_csv_append(buf, len, cap, c->has_weight ? ",seed,weight" : ",seed");
}

char *gs_sweep_results_csv(const gs_sweep_cases *c, const gs_sweep_outcomes *o, size_t *len_out)
{
    char *buf = NULL;
    size_t len = 0, cap = 0;
    append_header_head(&buf, &len, &cap, c);
    gs_csv_append(&buf, &len, &cap, ",status");
    for (int i = 0; i < GS_SWEEP_NCOLUMNS; i++) {
        if (!o->has_column[i]) continue;
        gs_csv_append(&buf, &len, &cap, ",");
        gs_csv_append(&buf, &len, &cap, GS_SWEEP_COLUMNS[i].name);
    }
    gs_csv_append(&buf, &len, &cap, ",message\n");
    for (int r = 0; r < c->n; r++) {
        const gs_sweep_outcome *oc = &o->o[r];
        append_case_head(&buf, &len, &cap, c, &c->cases[r]);
        gs_csv_append(&buf, &len, &cap,
                      oc->state == GS_CASE_OK       ? ",ok"
                      : oc->state == GS_CASE_FAILED ? ",failed"
                                                    : ",missing");
        for (int i = 0; i < GS_SWEEP_NCOLUMNS; i++)
            if (o->has_column[i]) append_number(&buf, &len, &cap, oc->values[i]);
        gs_csv_append(&buf, &len, &cap, ",");
        gs_csv_field(&buf, &len, &cap, oc->state == GS_CASE_FAILED ? oc->message : "");
        gs_csv_append(&buf, &len, &cap, "\n");
    }
    if (len_out) *len_out = len;
    return buf;
}

char *gs_sweep_timing_csv(const gs_sweep_cases *c, const gs_sweep_outcomes *o, size_t *len_out)
{
    char *buf = NULL;
    size_t len = 0, cap = 0;
    gs_csv_append(&buf, &len, &cap, "case_id,status,wall_s,host\n");
    for (int r = 0; r < c->n; r++) {
        const gs_sweep_outcome *oc = &o->o[r];
        gs_csv_append(&buf, &len, &cap, c->cases[r].id);
        gs_csv_append(&buf, &len, &cap,
                      oc->state == GS_CASE_OK       ? ",ok"
                      : oc->state == GS_CASE_FAILED ? ",failed"
                                                    : ",missing");
        append_number(&buf, &len, &cap, oc->wall_s);
        gs_csv_append(&buf, &len, &cap, ",");
        gs_csv_field(&buf, &len, &cap, oc->host);
        gs_csv_append(&buf, &len, &cap, "\n");
    }
    if (len_out) *len_out = len;
    return buf;
}

/* Share of band b's occurrence that falls in bin i: bins inside the band
 * split its monthly weight in the ratio of their annual weights. */
static int bin_in_band(const gs_sweep_bin *bin, const double band[2])
{
    const double eps = 1e-9;
    return bin->hs_lo_m >= band[0] - eps && bin->hs_hi_m <= band[1] + eps;
}

static void month_weights(const gs_sweep_scatter *sc, int m, double *w)
{
    for (int i = 0; i < sc->nbins; i++) w[i] = 0;
    for (int b = 0; b < sc->nmonth_bands; b++) {
        double annual = 0;
        for (int i = 0; i < sc->nbins; i++)
            if (bin_in_band(&sc->bins[i], sc->month_bands_m[b])) annual += sc->bins[i].weight;
        if (annual <= 0) continue;
        for (int i = 0; i < sc->nbins; i++)
            if (bin_in_band(&sc->bins[i], sc->month_bands_m[b]))
                w[i] += sc->month_weights[b][m] * sc->bins[i].weight / annual;
    }
}

typedef struct bin_acc {
    double w_sum, speed, below, slack, tmax, snaps_per_s, fatigue_per_h;
    int snaps_n, fatigue_n;
} bin_acc;

/* Weighted expectations over bins with weights w (need not be normalised). */
static void expect(const gs_climate *cl, const double *w, const double *below, const double *tmax, const double *snaps,
                   const double *fat, int nbins, bin_acc *a)
{
    memset(a, 0, sizeof *a);
    double w_snaps = 0, w_fat = 0;
    for (int i = 0; i < nbins; i++) {
        if (!cl->bin_cases_ok[i] || w[i] <= 0) continue;
        a->w_sum += w[i];
        a->speed += w[i] * cl->bin_speed_m_s[i];
        a->below += w[i] * below[i];
        a->slack += w[i] * cl->bin_slack_fraction[i];
        a->tmax += w[i] * tmax[i];
        if (isfinite(snaps[i])) {
            a->snaps_per_s += w[i] * snaps[i];
            w_snaps += w[i];
        }
        if (isfinite(fat[i])) {
            a->fatigue_per_h += w[i] * fat[i];
            w_fat += w[i];
        }
    }
    if (a->w_sum > 0) {
        a->speed /= a->w_sum;
        a->below /= a->w_sum;
        a->slack /= a->w_sum;
        a->tmax /= a->w_sum;
    }
    /* rates only when every weighted bin has them */
    a->snaps_per_s = w_snaps > 0 && fabs(w_snaps - a->w_sum) < 1e-12 ? a->snaps_per_s / a->w_sum : NAN;
    a->fatigue_per_h = w_fat > 0 && fabs(w_fat - a->w_sum) < 1e-12 ? a->fatigue_per_h / a->w_sum : NAN;
}

int gs_climate_compute(const gs_sweep *sw, const gs_sweep_cases *c, const gs_sweep_outcomes *o, gs_climate *cl)
{
    memset(cl, 0, sizeof *cl);
    const gs_sweep_scatter *sc = &sw->scatter;
    if (!sc->present || sw->naxes > 0) return -1;
    int nb = sc->nbins;
    cl->nbins = nb;
    cl->speed_threshold_m_s = sc->speed_threshold_m_s;
    cl->bin_speed_m_s = calloc((size_t)nb, sizeof *cl->bin_speed_m_s);
    cl->bin_speed_spread_m_s = calloc((size_t)nb, sizeof *cl->bin_speed_spread_m_s);
    cl->bin_slack_fraction = calloc((size_t)nb, sizeof *cl->bin_slack_fraction);
    cl->bin_tension_max_n = calloc((size_t)nb, sizeof *cl->bin_tension_max_n);
    cl->bin_cases_ok = calloc((size_t)nb, sizeof *cl->bin_cases_ok);
    double *below = calloc((size_t)nb, sizeof *below), *tmax = calloc((size_t)nb, sizeof *tmax);
    double *snaps = calloc((size_t)nb, sizeof *snaps), *fat = calloc((size_t)nb, sizeof *fat);
    double *sum2 = calloc((size_t)nb, sizeof *sum2), *w = calloc((size_t)nb, sizeof *w);
    int *nsnaps = calloc((size_t)nb, sizeof *nsnaps), *nfat = calloc((size_t)nb, sizeof *nfat);
    if (!cl->bin_speed_m_s || !cl->bin_speed_spread_m_s || !cl->bin_slack_fraction || !cl->bin_tension_max_n ||
        !cl->bin_cases_ok || !below || !tmax || !snaps || !fat || !sum2 || !w || !nsnaps || !nfat)
        abort();
    /* case order: sums run in the same order whatever ran the cases */
    for (int r = 0; r < c->n; r++) {
        const gs_sweep_outcome *oc = &o->o[r];
        int b = c->cases[r].bin;
        if (oc->state == GS_CASE_FAILED) cl->cases_failed++;
        if (oc->state != GS_CASE_OK || b < 0) continue;
        cl->cases_ok++;
        double u = oc->values[COL_SPEED];
        cl->bin_cases_ok[b]++;
        cl->bin_speed_m_s[b] += u;
        sum2[b] += u * u;
        below[b] += u < sc->speed_threshold_m_s ? 1.0 : 0.0;
        cl->bin_slack_fraction[b] += oc->values[COL_SLACK];
        tmax[b] += oc->values[COL_TMAX];
        if (isfinite(oc->values[COL_SNAPS]) && oc->duration_s > 0) {
            snaps[b] += oc->values[COL_SNAPS] / oc->duration_s;
            nsnaps[b]++;
        }
        if (isfinite(oc->values[COL_FATIGUE])) {
            fat[b] += oc->values[COL_FATIGUE];
            nfat[b]++;
        }
    }
    for (int b = 0; b < nb; b++) {
        int n = cl->bin_cases_ok[b];
        if (!n) {
            cl->bin_speed_m_s[b] = cl->bin_speed_spread_m_s[b] = cl->bin_slack_fraction[b] = NAN;
            cl->bin_tension_max_n[b] = NAN;
            continue;
        }
        double m = cl->bin_speed_m_s[b] / n, v = sum2[b] / n - m * m;
        cl->bin_speed_m_s[b] = m;
        cl->bin_speed_spread_m_s[b] = v > 0 ? sqrt(v) : 0;
        cl->bin_slack_fraction[b] /= n;
        below[b] /= n;
        tmax[b] /= n;
        cl->bin_tension_max_n[b] = tmax[b];
        snaps[b] = nsnaps[b] == n ? snaps[b] / n : NAN;
        fat[b] = nfat[b] == n ? fat[b] / n : NAN;
        w[b] = sc->bins[b].weight;
    }
    for (int b = 0; b < nb; b++)
        if (!cl->bin_cases_ok[b]) w[b] = 0;
    bin_acc a;
    expect(cl, w, below, tmax, snaps, fat, nb, &a);
    cl->weight_covered = a.w_sum;
    cl->expected_sg_speed_m_s = a.w_sum > 0 ? a.speed : NAN;
    cl->probability_below = a.w_sum > 0 ? a.below : NAN;
    cl->expected_slack_fraction = a.w_sum > 0 ? a.slack : NAN;
    cl->expected_tension_max_n = a.w_sum > 0 ? a.tmax : NAN;
    cl->snap_loads_per_day = a.snaps_per_s * 86400.0;
    cl->annual_fatigue_damage = a.fatigue_per_h * 24.0 * 365.25;
    if (sc->nmonth_bands > 0) {
        cl->has_months = 1;
        for (int m = 0; m < GS_SWEEP_MONTHS; m++) {
            month_weights(sc, m, w);
            expect(cl, w, below, tmax, snaps, fat, nb, &a);
            cl->months[m].expected_sg_speed_m_s = a.w_sum > 0 ? a.speed : NAN;
            cl->months[m].probability_below = a.w_sum > 0 ? a.below : NAN;
            cl->months[m].expected_slack_fraction = a.w_sum > 0 ? a.slack : NAN;
        }
    }
    free(below);
    free(tmax);
    free(snaps);
    free(fat);
    free(sum2);
    free(w);
    free(nsnaps);
    free(nfat);
    return 0;
}

void gs_climate_free(gs_climate *cl)
{
    free(cl->bin_speed_m_s);
    free(cl->bin_speed_spread_m_s);
    free(cl->bin_slack_fraction);
    free(cl->bin_tension_max_n);
    free(cl->bin_cases_ok);
    memset(cl, 0, sizeof *cl);
}

static void key_number(gs_json *j, const char *key, double v)
{
    gs_json_key(j, key);
    gs_json_number(j, v);
}

static void key_pair(gs_json *j, const char *key, double a, double b)
{
    gs_json_key(j, key);
    gs_json_array_begin_inline(j);
    gs_json_number(j, a);
    gs_json_number(j, b);
    gs_json_array_end(j);
}

void gs_climate_write_json(const gs_sweep *sw, const gs_climate *cl, FILE *f)
{
    gs_json j;
    gs_json_init(&j, f, 0);
    gs_json_object_begin(&j);
    gs_json_member_string(&j, "sweep", sw->name);
    gs_json_member_int(&j, "bins", cl->nbins);
    gs_json_member_int(&j, "cases_ok", cl->cases_ok);
    gs_json_member_int(&j, "cases_failed", cl->cases_failed);
    key_number(&j, "weight_covered", cl->weight_covered);
    key_number(&j, "speed_threshold_m_s", cl->speed_threshold_m_s);
    key_number(&j, "expected_sg_speed_m_s", cl->expected_sg_speed_m_s);
    key_number(&j, "probability_sg_speed_below_threshold", cl->probability_below);
    key_number(&j, "expected_slack_fraction", cl->expected_slack_fraction);
    key_number(&j, "expected_tension_max_n", cl->expected_tension_max_n);
    key_number(&j, "snap_loads_per_day", cl->snap_loads_per_day);
    key_number(&j, "annual_fatigue_damage", cl->annual_fatigue_damage);
    gs_json_key(&j, "by_bin");
    gs_json_array_begin(&j);
    for (int b = 0; b < cl->nbins; b++) {
        const gs_sweep_bin *bin = &sw->scatter.bins[b];
        gs_json_object_begin(&j);
        key_pair(&j, "hs_m", bin->hs_lo_m, bin->hs_hi_m);
        key_pair(&j, "period_s", bin->period_lo_s, bin->period_hi_s);
        key_number(&j, "run_hs_m", bin->hs_m);
        key_number(&j, "run_period_s", bin->period_s);
        key_number(&j, "weight", bin->weight);
        gs_json_member_int(&j, "cases_ok", cl->bin_cases_ok[b]);
        key_number(&j, "sg_speed_mean_m_s", cl->bin_speed_m_s[b]);
        key_number(&j, "sg_speed_seed_std_m_s", cl->bin_speed_spread_m_s[b]);
        key_number(&j, "slack_fraction", cl->bin_slack_fraction[b]);
        key_number(&j, "tension_max_n", cl->bin_tension_max_n[b]);
        gs_json_object_end(&j);
    }
    gs_json_array_end(&j);
    gs_json_key(&j, "by_month");
    if (!cl->has_months) {
        gs_json_null(&j);
    } else {
        gs_json_object_begin(&j);
        for (int m = 0; m < GS_SWEEP_MONTHS; m++) {
            gs_json_key(&j, GS_SWEEP_MONTH_NAMES[m]);
            gs_json_object_begin(&j);
            key_number(&j, "expected_sg_speed_m_s", cl->months[m].expected_sg_speed_m_s);
            key_number(&j, "probability_sg_speed_below_threshold", cl->months[m].probability_below);
            key_number(&j, "expected_slack_fraction", cl->months[m].expected_slack_fraction);
            gs_json_object_end(&j);
        }
        gs_json_object_end(&j);
    }
    gs_json_object_end(&j);
    fputc('\n', f);
}

int gs_sweep_edges_insert(double (*list)[2], int n, double lo, double hi)
{
    for (int k = 0; k < n; k++)
        if (list[k][0] == lo && list[k][1] == hi) return n;
    int at = n++;
    while (at > 0 && (list[at - 1][0] > lo || (list[at - 1][0] == lo && list[at - 1][1] > hi))) {
        list[at][0] = list[at - 1][0];
        list[at][1] = list[at - 1][1];
        at--;
    }
    list[at][0] = lo;
    list[at][1] = hi;
    return n;
}

/* Distinct edges of one bin dimension, sorted: the table's rows / columns. */
static int distinct(const gs_sweep_scatter *sc, int period, double (*out)[2])
{
    int n = 0;
    for (int i = 0; i < sc->nbins; i++)
        n = gs_sweep_edges_insert(out, n, period ? sc->bins[i].period_lo_s : sc->bins[i].hs_lo_m,
                                  period ? sc->bins[i].period_hi_s : sc->bins[i].hs_hi_m);
    return n;
}

static void print_value(FILE *f, double v, const char *fmt, const char *needs)
{
    if (isfinite(v))
        fprintf(f, fmt, v);
    else
        fprintf(f, "n/a (the summaries have no umbilical.%s)", needs);
}

void gs_climate_print(const gs_sweep *sw, const gs_climate *cl, FILE *f)
{
    const gs_sweep_scatter *sc = &sw->scatter;
    double(*rows)[2] = calloc((size_t)sc->nbins, sizeof *rows);
    double(*cols)[2] = calloc((size_t)sc->nbins, sizeof *cols);
    if (!rows || !cols) abort();
    int nr = distinct(sc, 0, rows), nc = distinct(sc, 1, cols);
    fprintf(f, "\nclimate %s: mean SG speed (m/s) per bin, occurrence weight in brackets\n", sw->name);
    fprintf(f, "  %-13s", "Hs (m) \\ T (s)");
    for (int k = 0; k < nc; k++) {
        char h[32];
        snprintf(h, sizeof h, "%g-%g", cols[k][0], cols[k][1]);
        fprintf(f, " %16s", h);
    }
    fputc('\n', f);
    for (int r = 0; r < nr; r++) {
        char h[32];
        snprintf(h, sizeof h, "%g-%g", rows[r][0], rows[r][1]);
        fprintf(f, "  %-13s", h);
        for (int k = 0; k < nc; k++) {
            int b = -1;
            for (int i = 0; i < sc->nbins; i++)
                if (sc->bins[i].hs_lo_m == rows[r][0] && sc->bins[i].hs_hi_m == rows[r][1] &&
                    sc->bins[i].period_lo_s == cols[k][0] && sc->bins[i].period_hi_s == cols[k][1])
                    b = i;
            char cell[40] = "-";
            if (b >= 0 && isfinite(cl->bin_speed_m_s[b]))
                snprintf(cell, sizeof cell, "%.3f (%.2f%%)", cl->bin_speed_m_s[b], 100 * sc->bins[b].weight);
            else if (b >= 0)
                snprintf(cell, sizeof cell, "failed (%.2f%%)", 100 * sc->bins[b].weight);
            fprintf(f, " %16s", cell);
        }
        fputc('\n', f);
    }
    fprintf(f, "  expected SG speed          %.3f m/s (over %.1f %% of the occurrence weight)\n",
            cl->expected_sg_speed_m_s, 100 * cl->weight_covered);
    fprintf(f, "  P(speed < %.2f m/s)        %.1f %%\n", cl->speed_threshold_m_s, 100 * cl->probability_below);
    fprintf(f, "  expected slack fraction    %.1f %%\n", 100 * cl->expected_slack_fraction);
    fprintf(f, "  expected max tension       %.0f N\n", cl->expected_tension_max_n);
    fprintf(f, "  snap loads per day         ");
    print_value(f, cl->snap_loads_per_day, "%.1f", "snap_count");
    fprintf(f, "\n  annual fatigue damage      ");
    print_value(f, cl->annual_fatigue_damage, "%.3g", "fatigue_damage_per_hour");
    fputc('\n', f);
    if (cl->has_months) {
        fprintf(f, "  by month (Table 3 weights):");
        for (int m = 0; m < GS_SWEEP_MONTHS; m++)
            fprintf(f, "%s %.3s %.3f", m ? "," : "", GS_SWEEP_MONTH_NAMES[m], cl->months[m].expected_sg_speed_m_s);
        fprintf(f, " m/s\n");
    }
    free(rows);
    free(cols);
}
