/* sweep_figures: see sweep_figures.h. results.csv is read as a table of
 * strings (RFC 4180 quoting); climate.json and the case summaries with the
 * strict JSON reader. The heat map and the polar are drawn on the chart's
 * axes (speed-map) or on their own (speed-polar, whose axes are circles). */
#define _POSIX_C_SOURCE 200809L
#include "sweep_figures.h"

#include <math.h>
#include <pango/pangocairo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart.h"
#include "json_read.h"

#define FONT "DejaVu Sans"

int gs_sweep_figure_from_name(const char *name)
{
    static const char *const NAMES[] = {"speed-map", "speed-polar", "sweep-scatter",
                                        "slack-map", "tension-map", "climate-months"};
    for (int i = 0; i < 6; i++)
        if (!strcmp(name, NAMES[i])) return i;
    return -1;
}

typedef struct table {
    int ncols, nrows;
    char **head;
    char ***rows;
} table;

static void table_free(table *t)
{
    for (int c = 0; c < t->ncols; c++) free(t->head[c]);
    for (int r = 0; r < t->nrows; r++) {
        for (int c = 0; c < t->ncols; c++) free(t->rows[r][c]);
        free(t->rows[r]);
    }
    free(t->head);
    free(t->rows);
    memset(t, 0, sizeof *t);
}

/* One CSV record from *p: fields into out (up to max), returns the count. */
static int csv_record(const char **p, char **out, int max)
{
    int n = 0;
    const char *s = *p;
    for (;;) {
        char buf[2048];
        size_t len = 0;
        if (*s == '"') {
            s++;
            while (*s && !(*s == '"' && s[1] != '"')) {
                if (*s == '"') s++;
                if (len + 1 < sizeof buf) buf[len++] = *s;
                s++;
            }
            if (*s == '"') s++;
        } else {
            while (*s && *s != ',' && *s != '\n' && *s != '\r') {
                if (len + 1 < sizeof buf) buf[len++] = *s;
                s++;
            }
        }
        buf[len] = '\0';
        if (n < max) out[n] = strdup(buf);
        n++;
        if (*s == ',') {
            s++;
            continue;
        }
        if (*s == '\r') s++;
        if (*s == '\n') s++;
        break;
    }
    *p = s;
    return n;
}

static int table_load(const char *path, table *t, gs_error *err)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "rb");
    if (!f) return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot open (is this a finished sweep folder?)");
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = calloc((size_t)size + 1, 1);
    if (!text || fread(text, 1, (size_t)size, f) != (size_t)size) {
        fclose(f);
        free(text);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot read");
    }
    fclose(f);
    const char *p = text;
    char *fields[256];
    t->ncols = csv_record(&p, fields, 256);
    if (t->ncols > 256) t->ncols = 256;
    t->head = calloc((size_t)t->ncols, sizeof *t->head);
    memcpy(t->head, fields, (size_t)t->ncols * sizeof *fields);
    int cap = 0;
    while (*p) {
        int n = csv_record(&p, fields, 256);
        if (n != t->ncols) {
            for (int i = 0; i < n && i < 256; i++) free(fields[i]);
            free(text);
            table_free(t);
            return gs_error_set(err, GS_ERR_INPUT, path, t->nrows + 2, NULL, "expected %d fields, got %d", t->ncols, n);
        }
        if (t->nrows == cap) {
            cap = cap ? 2 * cap : 64;
            t->rows = realloc(t->rows, (size_t)cap * sizeof *t->rows);
        }
        t->rows[t->nrows] = calloc((size_t)n, sizeof(char *));
        memcpy(t->rows[t->nrows], fields, (size_t)n * sizeof *fields);
        t->nrows++;
    }
    free(text);
    return 0;
}

static int column(const table *t, const char *name)
{
    for (int c = 0; c < t->ncols; c++)
        if (!strcmp(t->head[c], name)) return c;
    return -1;
}

static double num(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    return end != s && !*end ? v : NAN;
}

static int load_results(const char *dir, table *t, gs_error *err)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/results.csv", dir);
    return table_load(path, t, err);
}

static int is_ok(const table *t, int r)
{
    int s = column(t, "status");
    return s >= 0 && !strcmp(t->rows[r][s], "ok");
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Distinct finite values of v (n of them), sorted, into out; returns count. */
static int distinct_values(const double *v, int n, double *out)
{
    int k = 0;
    for (int i = 0; i < n; i++) {
        if (!isfinite(v[i])) continue;
        int seen = 0;
        for (int j = 0; j < k; j++) seen |= fabs(out[j] - v[i]) <= 1e-9 * (1 + fabs(v[i]));
        if (!seen) out[k++] = v[i];
    }
    qsort(out, (size_t)k, sizeof *out, cmp_double);
    return k;
}

static void setup_chart(gs_chart *ch, const gs_sweep_plot_desc *d)
{
    memset(ch, 0, sizeof *ch);
    ch->title = d->title;
    ch->font_pt = d->font_size_pt > 0 ? d->font_size_pt : 9;
    ch->line_pt = 1.1;
}

static int draw_scatter(cairo_t *cr, double w, double h, const gs_sweep_plot_desc *d, gs_error *err)
{
    table t;
    if (load_results(d->dir, &t, err)) return -1;
    const char *xk = d->x_key ? d->x_key : (t.ncols > 1 ? t.head[1] : "");
    const char *yk = d->y_col ? d->y_col : "sg_speed_mean_m_s";
    int xc = column(&t, xk), yc = column(&t, yk);
    char path[1200];
    snprintf(path, sizeof path, "%s/results.csv", d->dir);
    if (xc < 0 || yc < 0) {
        table_free(&t);
        return gs_error_set(err, GS_ERR_INPUT, path, 1, xc < 0 ? xk : yk, "no such column");
    }
    double *x = calloc((size_t)t.nrows + 1, sizeof *x), *y = calloc((size_t)t.nrows + 1, sizeof *y);
    double *ux = calloc((size_t)t.nrows + 1, sizeof *ux), *my = calloc((size_t)t.nrows + 1, sizeof *my);
    int n = 0;
    for (int r = 0; r < t.nrows; r++) {
        if (!is_ok(&t, r)) continue;
        x[n] = num(t.rows[r][xc]);
        y[n] = num(t.rows[r][yc]);
        if (isfinite(x[n]) && isfinite(y[n])) n++;
    }
    int nu = distinct_values(x, n, ux);
    for (int k = 0; k < nu; k++) {
        double s = 0;
        int c = 0;
        for (int i = 0; i < n; i++)
            if (fabs(x[i] - ux[k]) <= 1e-9 * (1 + fabs(ux[k]))) {
                s += y[i];
                c++;
            }
        my[k] = s / c;
    }
    gs_chart ch;
    setup_chart(&ch, d);
    snprintf(ch.xlabel, sizeof ch.xlabel, "%s", xk);
    snprintf(ch.ylabel, sizeof ch.ylabel, "%s", yk);
    gs_line_style pts = {gs_chart_palette(0), 0, GS_DASH_SOLID, GS_MARK_OPEN_CIRCLE, 3.2};
    gs_line_style line = {gs_chart_palette(1), 1.3, GS_DASH_SOLID, GS_MARK_CIRCLE, 3.0};
    gs_chart_add_series(&ch, x, y, (size_t)n, (size_t)n, pts, 1);
    int seeds_per_value = nu > 0 ? n / nu : 0;
    if (nu < n) {
        gs_chart_add_series(&ch, ux, my, (size_t)nu, (size_t)nu, line, 1);
        gs_chart_add_legend(&ch, "every case (each seed)", pts);
        gs_chart_add_legend(&ch, "mean over seeds", line);
    }
    (void)seeds_per_value;
    int rc = gs_chart_draw(&ch, cr, w, h, d->info);
    if (rc) gs_error_set(err, GS_ERR_INPUT, path, 0, yk, "no finished case has a value in this column");
    free(x);
    free(y);
    free(ux);
    free(my);
    table_free(&t);
    return rc;
}

/* viridis-like ramp (five anchors of matplotlib's viridis, linear between). */
static gs_rgb ramp(double f)
{
    static const double A[5][3] = {{0.267, 0.005, 0.329},
                                   {0.229, 0.322, 0.545},
                                   {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383},
                                   {0.993, 0.906, 0.144}};
    if (!(f >= 0)) f = 0;
    if (f > 1) f = 1;
    double s = f * 4;
    int i = (int)s;
    if (i > 3) i = 3;
    double u = s - i;
    gs_rgb c = {A[i][0] + u * (A[i + 1][0] - A[i][0]), A[i][1] + u * (A[i + 1][1] - A[i][1]),
                A[i][2] + u * (A[i + 1][2] - A[i][2])};
    return c;
}

static void text_at(cairo_t *cr, double font_pt, const char *markup, double x, double y, gs_rgb color)
{
    PangoLayout *l = pango_cairo_create_layout(cr);
    PangoFontDescription *fd = pango_font_description_from_string(FONT);
    pango_font_description_set_absolute_size(fd, font_pt * PANGO_SCALE);
    pango_layout_set_font_description(l, fd);
    pango_layout_set_alignment(l, PANGO_ALIGN_CENTER);
    pango_layout_set_markup(l, markup, -1);
    int tw, th;
    pango_layout_get_size(l, &tw, &th);
    cairo_set_source_rgb(cr, color.r, color.g, color.b);
    cairo_move_to(cr, x - tw / (2.0 * PANGO_SCALE), y - th / (2.0 * PANGO_SCALE));
    pango_cairo_show_layout(cr, l);
    cairo_new_path(cr); /* no current point left for the next path to start from */
    pango_font_description_free(fd);
    g_object_unref(l);
}

/* What a heat map over the bins shows: a by_bin key of climate.json, its
 * occurrence-weighted expectation, and how to print both. */
typedef struct map_spec {
    const char *bin_key, *expected_key;
    const char *what;  /* "mean SG speed (m/s) over the seeds" */
    const char *cell;  /* printf of one cell's value */
    double cell_scale; /* 100 for percent */
    const char *year;  /* printf of the expectation, with its unit */
    int high_is_bad;   /* ramp reversed: bright for the good end */
} map_spec;

static const map_spec MAPS[] = {
    [GS_SWEEP_FIG_SPEED_MAP] = {"sg_speed_mean_m_s", "expected_sg_speed_m_s", "mean SG speed (m/s)",
                                "%.3f", 1, "%.3f m/s", 0},
    [GS_SWEEP_FIG_SLACK_MAP] = {"slack_fraction", "expected_slack_fraction",
                                "slack (% of steps)", "%.1f", 100, "%.1f %%", 1},
    [GS_SWEEP_FIG_TENSION_MAP] = {"tension_max_n", "expected_tension_max_n",
                                  "max. tension (kN)", "%.2f", 1e-3, "%.2f kN", 1},
};

static int draw_map(cairo_t *cr, double w, double h, const gs_sweep_plot_desc *d, gs_error *err)
{
    const map_spec *ms = &MAPS[d->figure];
    char path[1200];
    snprintf(path, sizeof path, "%s/climate.json", d->dir);
    gs_json cj;
    if (gs_json_load(path, &cj, err)) return -1;
    const gs_json *bins = gs_json_get(&cj, "by_bin");
    if (!bins || bins->type != GS_JSON_ARRAY || bins->n == 0) {
        gs_json_free(&cj);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, "by_bin", "no bins (not a scatter-diagram sweep?)");
    }
    int nb = bins->n;
    double *cx = calloc((size_t)nb * 2, sizeof *cx), *cy = calloc((size_t)nb * 2, sizeof *cy);
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < nb; i++) {
        const gs_json *b = &bins->items[i];
        const gs_json *hs = gs_json_get(b, "hs_m"), *tp = gs_json_get(b, "period_s");
        cx[2 * i] = tp->items[0].number;
        cx[2 * i + 1] = tp->items[1].number;
        cy[2 * i] = hs->items[0].number;
        cy[2 * i + 1] = hs->items[1].number;
        double u = ms->cell_scale * gs_json_get_number(b, ms->bin_key, NAN);
        if (isfinite(u)) {
            lo = fmin(lo, u);
            hi = fmax(hi, u);
        }
    }
    gs_chart ch;
    setup_chart(&ch, d);
    ch.x_tight = 1;
    ch.y_tight = 1; /* the bins' edges, not padded below Hs 0 */
    char year[64];
    snprintf(year, sizeof year, ms->year, ms->cell_scale * gs_json_get_number(&cj, ms->expected_key, NAN));
    snprintf(ch.xlabel, sizeof ch.xlabel,
             "peak period <i>T</i>p (s)\n<small>cells: %.20s, seed mean; occurrence. Year: %.12s</small>",
             ms->what, year);
    snprintf(ch.ylabel, sizeof ch.ylabel, "significant wave height <i>H</i>s (m)");
    gs_line_style none = {{0, 0, 0}, 0, GS_DASH_SOLID, GS_MARK_NONE, 0};
    gs_chart_add_series(&ch, cx, cy, 0, (size_t)nb * 2, none, 0);
    gs_plot_info info;
    memset(&info, 0, sizeof info);
    int rc = gs_chart_draw(&ch, cr, w, h, &info);
    if (rc == 0) {
        double fpt = ch.font_pt * 0.78;
        for (int i = 0; i < nb; i++) {
            const gs_json *b = &bins->items[i];
            double u = ms->cell_scale * gs_json_get_number(b, ms->bin_key, NAN);
            double wt = gs_json_get_number(b, "weight", NAN);
            double x0 = info.area_x + (cx[2 * i] - info.xmin) / (info.xmax - info.xmin) * info.area_w;
            double x1 = info.area_x + (cx[2 * i + 1] - info.xmin) / (info.xmax - info.xmin) * info.area_w;
            double y0 = info.area_y + info.area_h - (cy[2 * i] - info.ymin) / (info.ymax - info.ymin) * info.area_h;
            double y1 = info.area_y + info.area_h - (cy[2 * i + 1] - info.ymin) / (info.ymax - info.ymin) * info.area_h;
            double f = hi > lo ? (u - lo) / (hi - lo) : 0.5;
            gs_rgb c = isfinite(u) ? ramp(ms->high_is_bad ? 1 - f : f) : (gs_rgb){0.85, 0.85, 0.85};
            cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
            cairo_set_source_rgb(cr, c.r, c.g, c.b);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_set_line_width(cr, 0.8);
            cairo_stroke(cr);
            char txt[96], val[32];
            snprintf(val, sizeof val, ms->cell, u);
            if (isfinite(u))
                snprintf(txt, sizeof txt, "<b>%s</b>\n%.2f %%", val, 100 * wt);
            else
                snprintf(txt, sizeof txt, "failed\n%.2f %%", 100 * wt);
            double lum = 0.3 * c.r + 0.59 * c.g + 0.11 * c.b;
            gs_rgb tc = lum > 0.55 ? (gs_rgb){0, 0, 0} : (gs_rgb){1, 1, 1};
            if (y0 - y1 > 2.3 * fpt) {
                text_at(cr, fpt, txt, 0.5 * (x0 + x1), 0.5 * (y0 + y1), tc);
            } else if (y0 - y1 > 1.1 * fpt) { /* a thin row: the numbers on one line */
                if (isfinite(u)) snprintf(txt, sizeof txt, "<b>%s</b>  %.2f %%", val, 100 * wt);
                text_at(cr, fpt, txt, 0.5 * (x0 + x1), 0.5 * (y0 + y1), tc);
            }
        }
        if (d->info) *d->info = info;
    }
    free(cx);
    free(cy);
    gs_json_free(&cj);
    return rc;
}

/* climate.json's by_month: the expected speed per month, and the yearly
 * value as a dashed line. */
static int draw_months(cairo_t *cr, double w, double h, const gs_sweep_plot_desc *d, gs_error *err)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/climate.json", d->dir);
    gs_json cj;
    if (gs_json_load(path, &cj, err)) return -1;
    const gs_json *bm = gs_json_get(&cj, "by_month");
    if (!bm || bm->type != GS_JSON_OBJECT || bm->n != 12) {
        gs_json_free(&cj);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, "by_month",
                            "no monthly weights (the sweep's scatter has no months table)");
    }
    double x[12], y[12], yx[2] = {0.5, 12.5}, yy[2];
    for (int m = 0; m < 12; m++) {
        x[m] = m + 1;
        y[m] = gs_json_get_number(&bm->items[m], "expected_sg_speed_m_s", NAN);
    }
    yy[0] = yy[1] = gs_json_get_number(&cj, "expected_sg_speed_m_s", NAN);
    gs_chart ch;
    setup_chart(&ch, d);
    ch.x_tight = 1;
    snprintf(ch.xlabel, sizeof ch.xlabel, "month (1 = January)");
    snprintf(ch.ylabel, sizeof ch.ylabel, "expected SG speed (m/s)");
    gs_line_style line = {gs_chart_palette(0), 1.3, GS_DASH_SOLID, GS_MARK_CIRCLE, 3.2};
    gs_line_style year = {gs_chart_palette(1), 1.0, GS_DASH_DASHED, GS_MARK_NONE, 0};
    gs_chart_add_series(&ch, x, y, 12, 12, line, 1);
    gs_chart_add_series(&ch, yx, yy, 2, 2, year, 0);
    gs_chart_add_legend(&ch, "occurrence-weighted over the month's sea states", line);
    gs_chart_add_legend(&ch, "over the year", year);
    int rc = gs_chart_draw(&ch, cr, w, h, d->info);
    if (rc) gs_error_set(err, GS_ERR_INPUT, path, 0, "by_month", "no month has a finished case");
    gs_json_free(&cj);
    return rc;
}

/* The heading the case held: the PID target, else the initial heading. */
static double case_heading_deg(const char *dir, const char *id)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/cases/%s/summary.json", dir, id);
    gs_json s;
    gs_error e;
    if (gs_json_load(path, &s, &e)) return NAN;
    const gs_json *sc = gs_json_get(&s, "scene");
    double hd = gs_json_get_number(gs_json_get(sc, "control"), "heading_target_deg", NAN);
    if (!isfinite(hd)) hd = gs_json_get_number(gs_json_get(sc, "sim"), "initial_heading_deg", 0);
    gs_json_free(&s);
    return hd;
}

static int draw_polar(cairo_t *cr, double w, double h, const gs_sweep_plot_desc *d, gs_error *err)
{
    table t;
    if (load_results(d->dir, &t, err)) return -1;
    char path[1200];
    snprintf(path, sizeof path, "%s/results.csv", d->dir);
    int dc = column(&t, "sea.direction_deg"), hc = column(&t, "sea.hs_m"), uc = column(&t, "sg_speed_mean_m_s");
    if (dc < 0 || uc < 0) {
        table_free(&t);
        return gs_error_set(err, GS_ERR_INPUT, path, 1, "sea.direction_deg",
                            "speed-polar needs a sweep over sea.direction_deg");
    }
    int n = t.nrows;
    double *rel = calloc((size_t)n + 1, sizeof *rel), *u = calloc((size_t)n + 1, sizeof *u);
    double *hs = calloc((size_t)n + 1, sizeof *hs), *uh = calloc((size_t)n + 1, sizeof *uh);
    double umax = 0;
    for (int r = 0; r < n; r++) {
        rel[r] = u[r] = NAN;
        hs[r] = hc >= 0 ? num(t.rows[r][hc]) : 0;
        if (!is_ok(&t, r)) continue;
        double hd = case_heading_deg(d->dir, t.rows[r][0]);
        /* waves travel toward direction_deg, so they come from it + 180 */
        double a = fmod(num(t.rows[r][dc]) + 180 - hd, 360);
        if (a < 0) a += 360;
        if (a >= 359.9999) a = 0;
        rel[r] = a;
        u[r] = num(t.rows[r][uc]);
        if (isfinite(u[r])) umax = fmax(umax, u[r]);
    }
    int nh = distinct_values(hs, n, uh);
    double font = d->font_size_pt > 0 ? d->font_size_pt : 9;
    double top = d->title ? 2.2 * font : 0.8 * font;
    double cxp = 0.5 * w, cyp = top + 0.5 * (h - top - 1.8 * font);
    double R = fmin(0.5 * w - 5 * font, 0.5 * (h - top - 1.8 * font) - 1.6 * font);
    double step = umax > 0.4 ? 0.1 : umax > 0.2 ? 0.05 : 0.02;
    double rmax = step * ceil(umax / step + 1e-9);
    if (!(rmax > 0)) rmax = step;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    if (d->title) text_at(cr, font * 1.1, d->title, 0.5 * w, 1.1 * font, (gs_rgb){0, 0, 0});
    cairo_set_line_width(cr, 0.5);
    for (double r = step; r <= rmax + 1e-9; r += step) {
        cairo_set_source_rgb(cr, 0.82, 0.82, 0.82);
        cairo_arc(cr, cxp, cyp, R * r / rmax, 0, 2 * G_PI);
        cairo_stroke(cr);
        char lab[32];
        snprintf(lab, sizeof lab, "%.2g", r);
        /* along the 15 deg line, between the spokes */
        double rr = R * r / rmax;
        text_at(cr, font * 0.8, lab, cxp + rr * sin(G_PI / 12), cyp - rr * cos(G_PI / 12), (gs_rgb){0.4, 0.4, 0.4});
    }
    for (int a = 0; a < 360; a += 30) {
        double th = a * G_PI / 180;
        cairo_set_source_rgb(cr, 0.82, 0.82, 0.82);
        cairo_move_to(cr, cxp, cyp);
        cairo_line_to(cr, cxp + R * sin(th), cyp - R * cos(th));
        cairo_stroke(cr);
        char lab[48];
        snprintf(lab, sizeof lab, a == 0 ? "0° head" : a == 180 ? "180° following" : "%d°", a);
        text_at(cr, font * 0.85, lab, cxp + (R + 1.6 * font) * sin(th), cyp - (R + 1.0 * font) * cos(th),
                (gs_rgb){0.2, 0.2, 0.2});
    }
    double *ua = calloc((size_t)n + 1, sizeof *ua), *um = calloc((size_t)n + 1, sizeof *um);
    for (int k = 0; k < nh; k++) {
        /* this Hs: the mean speed per relative direction, in angle order */
        double *sel = calloc((size_t)n + 1, sizeof *sel);
        for (int r = 0; r < n; r++) sel[r] = fabs(hs[r] - uh[k]) <= 1e-9 * (1 + uh[k]) ? rel[r] : NAN;
        int na = distinct_values(sel, n, ua);
        for (int i = 0; i < na; i++) {
            double s = 0;
            int c = 0;
            for (int r = 0; r < n; r++)
                if (isfinite(sel[r]) && fabs(sel[r] - ua[i]) < 1e-6 && isfinite(u[r])) {
                    s += u[r];
                    c++;
                }
            um[i] = c ? s / c : NAN;
        }
        gs_rgb col = gs_chart_palette(k);
        cairo_set_source_rgb(cr, col.r, col.g, col.b);
        cairo_set_line_width(cr, 1.4);
        for (int i = 0; i <= na; i++) {
            int j = i % (na ? na : 1);
            if (!na || !isfinite(um[j])) continue;
            double th = ua[j] * G_PI / 180, rr = R * um[j] / rmax;
            double px = cxp + rr * sin(th), py = cyp - rr * cos(th);
            if (i == 0)
                cairo_move_to(cr, px, py);
            else if (i < na || ua[0] + 360 - ua[na - 1] <= 60.0001) /* close only a full circle */
                cairo_line_to(cr, px, py);
        }
        cairo_stroke(cr);
        for (int i = 0; i < na; i++) {
            if (!isfinite(um[i])) continue;
            double th = ua[i] * G_PI / 180, rr = R * um[i] / rmax;
            cairo_arc(cr, cxp + rr * sin(th), cyp - rr * cos(th), 1.6, 0, 2 * G_PI);
            cairo_fill(cr);
        }
        char lab[64];
        if (hc >= 0)
            snprintf(lab, sizeof lab, "<i>H</i>s %g m", uh[k]);
        else
            snprintf(lab, sizeof lab, "mean SG speed");
        text_at(cr, font * 0.9, lab, 4 * font, top + (1.2 + 1.3 * k) * font, col);
        free(sel);
    }
    text_at(cr, font * 0.85, "mean SG surge speed (m/s) against the direction the waves come from, relative to the bow",
            0.5 * w, h - 0.8 * font, (gs_rgb){0.2, 0.2, 0.2});
    free(ua);
    free(um);
    free(rel);
    free(u);
    free(hs);
    free(uh);
    table_free(&t);
    if (nh == 0 || umax <= 0)
        return gs_error_set(err, GS_ERR_INPUT, path, 0, "sg_speed_mean_m_s", "no finished case to plot");
    return 0;
}

int gs_sweep_plot_draw(cairo_t *cr, double width, double height, const gs_sweep_plot_desc *d, gs_error *err)
{
    switch (d->figure) {
        case GS_SWEEP_FIG_SPEED_MAP:
        case GS_SWEEP_FIG_SLACK_MAP:
        case GS_SWEEP_FIG_TENSION_MAP:
            return draw_map(cr, width, height, d, err);
        case GS_SWEEP_FIG_SPEED_POLAR:
            return draw_polar(cr, width, height, d, err);
        case GS_SWEEP_FIG_SCATTER:
            return draw_scatter(cr, width, height, d, err);
        case GS_SWEEP_FIG_MONTHS:
            return draw_months(cr, width, height, d, err);
    }
    return gs_error_set(err, GS_ERR_INPUT, NULL, 0, NULL, "unknown sweep figure");
}

static int draw_cb(cairo_t *cr, double w, double h, const void *user, gs_error *err)
{
    return gs_sweep_plot_draw(cr, w, h, (const gs_sweep_plot_desc *)user, err);
}

int gs_sweep_plot_write(const char *path, const gs_plot_file_desc *file, const gs_sweep_plot_desc *d, gs_error *err)
{
    return gs_plot_write_with(path, file, d->title, draw_cb, d, err);
}
