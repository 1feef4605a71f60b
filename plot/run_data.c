/* run_data: strict reader of timeseries.csv plus summary.json; see
 * run_data.h. Every row must have as many fields as the header and every
 * field we use must be a finite number (heading_target_deg may be "nan"),
 * and time must increase: a truncated or hand-edited file fails loudly with
 * its line number instead of producing a plausible-looking wrong figure. */
#include "run_data.h"

#include "constants.h"
#include "record.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const COL_NAMES[GS_COL_COUNT] = {
    "t_s",
    "sf_north_m",
    "sf_east_m",
    "sf_down_m",
    "sf_heading_deg",
    "sf_u_m_s",
    "sf_v_m_s",
    "sf_w_m_s",
    "sf_r_deg_s",
    "sg_north_m",
    "sg_east_m",
    "sg_down_m",
    "sg_heading_deg",
    "sg_u_m_s",
    "sg_v_m_s",
    "sg_w_m_s",
    "sg_r_deg_s",
    "rudder_deg",
    "foil_pitch_deg",
    "tension_n",
    "wave_elevation_sf_m",
    "foil_aoa_deg",
    "foil_thrust_n",
    "wave_elevation_ref_m",
    "heading_target_deg",
};

const char *gs_run_col_name(gs_run_col c) { return (c >= 0 && c < GS_COL_COUNT) ? COL_NAMES[c] : "?"; }

static int read_file(const char *path, char **out, size_t *len, gs_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot open: %s", strerror(errno));
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n + 1 >= cap) {
            cap = cap ? 2 * cap : 1 << 20;
            char *nb = realloc(buf, cap);
            if (!nb) {
                free(buf);
                fclose(f);
                return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "out of memory");
            }
            buf = nb;
        }
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(buf);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "read error");
    }
    buf[n] = '\0';
    *out = buf;
    *len = n;
    return 0;
}

/* One line [s, e) without its '\r'. Returns the start of the next line. */
static const char *next_line(const char *s, const char *end, const char **line_end)
{
    const char *e = memchr(s, '\n', (size_t)(end - s));
    const char *next = e ? e + 1 : end;
    if (!e) e = end;
    if (e > s && e[-1] == '\r') e--;
    *line_end = e;
    return next;
}

/* Splits [s, e) at commas into fields (pointers into a scratch copy). */
static int split(const char *s, const char *e, char *scratch, char **fields, int max)
{
    size_t len = (size_t)(e - s);
    memcpy(scratch, s, len);
    scratch[len] = '\0';
    int n = 0;
    char *p = scratch;
    for (;;) {
        if (n == max) return max + 1;
        fields[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

static int is_nan_word(const char *s) { return !strcmp(s, "nan") || !strcmp(s, "NaN") || !strcmp(s, "-nan"); }

typedef struct csv_header {
    int nfields;
    int field_of[GS_COL_COUNT]; /* field index per column, -1 absent */
} csv_header;

#define CSV_FIELDS_MAX 256

static int parse_header(const char *s, const char *e, char *scratch, const char *file, csv_header *h, gs_error *err)
{
    char *fields[CSV_FIELDS_MAX];
    int nf = split(s, e, scratch, fields, CSV_FIELDS_MAX);
    if (nf > CSV_FIELDS_MAX)
        return gs_error_set(err, GS_ERR_INPUT, file, 1, NULL, "header has more than %d columns", CSV_FIELDS_MAX);
    h->nfields = nf;
    for (int c = 0; c < GS_COL_COUNT; c++) h->field_of[c] = -1;
    for (int i = 0; i < nf; i++) {
        for (int c = 0; c < GS_COL_COUNT; c++) {
            if (strcmp(fields[i], COL_NAMES[c])) continue;
            if (h->field_of[c] >= 0)
                return gs_error_set(err, GS_ERR_INPUT, file, 1, COL_NAMES[c], "column appears twice in the header");
            h->field_of[c] = i;
        }
    }
    for (int c = 0; c < GS_COL_BASE_COUNT; c++)
        if (h->field_of[c] < 0)
            return gs_error_set(err, GS_ERR_INPUT, file, 1, COL_NAMES[c],
                                "required column missing from the header (is this a glidesim timeseries.csv?)");
    return 0;
}

static int alloc_columns(gs_run_data *run, size_t rows)
{
    for (int c = 0; c < GS_COL_COUNT; c++) {
        run->col[c] = malloc((rows ? rows : 1) * sizeof(double));
        if (!run->col[c]) return -1;
    }
    return 0;
}

static int parse_row(gs_run_data *run, const csv_header *h, char **fields, int line, const char *file, gs_error *err)
{
    size_t r = run->n;
    for (int c = 0; c < GS_COL_COUNT; c++) {
        int fi = h->field_of[c];
        if (fi < 0) {
            run->col[c][r] = NAN;
            continue;
        }
        const char *s = fields[fi];
        double v;
        if (c == GS_COL_HEADING_TARGET && is_nan_word(s)) {
            v = NAN;
        } else {
            char *endp;
            errno = 0;
            v = strtod(s, &endp);
            if (*s == '\0' || *endp != '\0' || (errno == ERANGE && fabs(v) > 1.0) || !isfinite(v))
                return gs_error_set(err, GS_ERR_INPUT, file, line, COL_NAMES[c], "'%s' is not a finite number", s);
        }
        run->col[c][r] = v;
    }
    if (r > 0 && !(run->col[GS_COL_T][r] > run->col[GS_COL_T][r - 1]))
        return gs_error_set(err, GS_ERR_INPUT, file, line, "t_s", "time does not increase (%.9g after %.9g)",
                            run->col[GS_COL_T][r], run->col[GS_COL_T][r - 1]);
    run->n++;
    return 0;
}

int gs_run_data_parse_csv(gs_run_data *run, const char *text, size_t len, const char *file, gs_error *err)
{
    const char *p = text, *end = text + len, *le;
    if (len == 0) return gs_error_set(err, GS_ERR_INPUT, file, 1, NULL, "empty file, expected a CSV header");
    size_t rows = 0, longest = 0;
    for (const char *q = text; q < end;) {
        const char *nq = next_line(q, end, &le);
        if ((size_t)(le - q) > longest) longest = (size_t)(le - q);
        if (le > q) rows++;
        q = nq;
    }
    char *scratch = malloc(longest + 1);
    if (!scratch || alloc_columns(run, rows)) {
        free(scratch);
        return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "out of memory");
    }
    csv_header h = {0};
    p = next_line(p, end, &le);
    int rc = parse_header(text, le, scratch, file, &h, err);
    char *fields[CSV_FIELDS_MAX + 1];
    for (int line = 2; rc == 0 && p < end; line++) {
        const char *s = p;
        p = next_line(p, end, &le);
        if (le == s) {
            if (p < end) rc = gs_error_set(err, GS_ERR_INPUT, file, line, NULL, "empty line inside the data");
            continue;
        }
        int nf = split(s, le, scratch, fields, CSV_FIELDS_MAX);
        if (nf != h.nfields)
            rc = gs_error_set(err, GS_ERR_INPUT, file, line, NULL, "%d fields, the header has %d", nf, h.nfields);
        else
            rc = parse_row(run, &h, fields, line, file, err);
    }
    free(scratch);
    if (rc) return -1;
    if (run->n < 2) return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "fewer than two data rows");
    for (int c = 0; c < GS_COL_COUNT; c++) run->has_col[c] = h.field_of[c] >= 0;
    for (size_t i = 0; i < run->n; i++)
        if (isfinite(run->col[GS_COL_HEADING_TARGET][i])) run->has_heading_target = 1;
    return 0;
}

/* Truncating copy (a long path only shortens the label). */
static void copy_str(char *dst, size_t size, const char *src)
{
    size_t n = strlen(src);
    if (n >= size) n = size - 1;
    memcpy(dst, src, n);
    dst[n] = '\0';
}

static void take_name(gs_run_data *run, const char *dir)
{
    copy_str(run->dir, sizeof run->dir, dir);
    size_t n = strlen(run->dir);
    while (n > 1 && run->dir[n - 1] == '/') run->dir[--n] = '\0';
    const char *slash = strrchr(run->dir, '/');
    copy_str(run->name, sizeof run->name, slash ? slash + 1 : run->dir);
}

static int read_summary(gs_run_data *run, const char *path, gs_error *err)
{
    if (gs_json_load(path, &run->summary, err)) return -1;
    if (run->summary.type != GS_JSON_OBJECT)
        return gs_error_set(err, GS_ERR_INPUT, path, 1, NULL, "expected a JSON object");
    /* A run's summary.json counts the rows of its timeseries.csv: fewer
     * rows is a truncated (or foreign) CSV, not a shorter run to plot. */
    double samples = gs_json_get_number(&run->summary, "samples", -1);
    if (samples >= 0 && samples != (double)run->n)
        return gs_error_set(err, GS_ERR_INPUT, path, 0, "samples",
                            "says the run has %.0f rows, but timeseries.csv has %zu: the CSV is truncated or from "
                            "another run",
                            samples, run->n);
    const gs_json *hd = gs_json_get(&run->summary, "heading");
    run->sf_mae_deg = gs_json_get_number(hd, "sf_mae_deg", NAN);
    run->sg_mae_deg = gs_json_get_number(hd, "sg_mae_deg", NAN);
    return 0;
}

int gs_run_data_load(gs_run_data *run, const char *dir, gs_error *err)
{
    memset(run, 0, sizeof *run);
    run->sf_mae_deg = run->sg_mae_deg = NAN;
    take_name(run, dir);
    char path[1100];
    snprintf(path, sizeof path, "%s/timeseries.csv", run->dir);
    char *text = NULL;
    size_t len = 0;
    if (read_file(path, &text, &len, err)) return -1;
    int rc = gs_run_data_parse_csv(run, text, len, path, err);
    free(text);
    if (rc == 0) {
        snprintf(path, sizeof path, "%s/summary.json", run->dir);
        rc = read_summary(run, path, err);
    }
    if (rc) gs_run_data_free(run);
    return rc;
}

static void put_body(gs_run_data *r, size_t i, int base, const gs_body_state *b)
{
    r->col[base + 0][i] = b->north_m;
    r->col[base + 1][i] = b->east_m;
    r->col[base + 2][i] = b->down_m;
    r->col[base + 3][i] = b->heading_rad / GS_DEG;
    r->col[base + 4][i] = b->u_m_s;
    r->col[base + 5][i] = b->v_m_s;
    r->col[base + 6][i] = b->w_m_s;
    r->col[base + 7][i] = b->r_rad_s / GS_DEG;
}

int gs_run_data_from_record(gs_run_data *run, const gs_record *rec, const char *name, gs_error *err)
{
    memset(run, 0, sizeof *run);
    run->sf_mae_deg = run->sg_mae_deg = NAN;
    copy_str(run->name, sizeof run->name, name ? name : "run");
    copy_str(run->dir, sizeof run->dir, run->name);
    if (!rec || rec->n == 0) return gs_error_set(err, GS_ERR_INPUT, NULL, 0, NULL, "the record has no samples");
    if (alloc_columns(run, rec->n)) {
        gs_run_data_free(run);
        return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
    }
    for (size_t i = 0; i < rec->n; i++) {
        const gs_sample *s = &rec->samples[i];
        run->col[GS_COL_T][i] = s->t_s;
        put_body(run, i, GS_COL_SF_NORTH, &s->sf);
        put_body(run, i, GS_COL_SG_NORTH, &s->sg);
        run->col[GS_COL_RUDDER][i] = s->rudder_rad / GS_DEG;
        run->col[GS_COL_FOIL_PITCH][i] = s->foil_pitch_rad / GS_DEG;
        run->col[GS_COL_TENSION][i] = s->tension_n;
        run->col[GS_COL_WAVE_SF][i] = s->wave_elevation_sf_m;
        run->col[GS_COL_FOIL_AOA][i] = s->foil_aoa_rad / GS_DEG;
        run->col[GS_COL_FOIL_THRUST][i] = s->foil_thrust_n;
        run->col[GS_COL_WAVE_REF][i] = s->wave_elevation_ref_m;
        run->col[GS_COL_HEADING_TARGET][i] = s->heading_target_rad / GS_DEG;
        if (isfinite(s->heading_target_rad)) run->has_heading_target = 1;
    }
    run->n = rec->n;
    for (int c = 0; c < GS_COL_COUNT; c++) run->has_col[c] = 1;
    return 0;
}

void gs_run_data_free(gs_run_data *run)
{
    for (int c = 0; c < GS_COL_COUNT; c++) free(run->col[c]);
    gs_json_free(&run->summary);
    memset(run, 0, sizeof *run);
}
