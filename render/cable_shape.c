/* cable_shape: interpolating the recorded cable and its drawn centre line;
 * see cable_shape.h. */
#include "cable_shape.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void gs_cable_frame_init(gs_cable_frame *f) { memset(f, 0, sizeof *f); }

void gs_cable_frame_free(gs_cable_frame *f)
{
    free(f->node_ned_m);
    free(f->tension_n);
    memset(f, 0, sizeof *f);
}

static int reserve(gs_cable_frame *f, int n_nodes)
{
    if (n_nodes < 2) return -1;
    if (n_nodes <= f->cap_nodes) return 0;
    double *nodes = realloc(f->node_ned_m, sizeof(double) * 3 * (size_t)n_nodes);
    if (!nodes) return -1;
    f->node_ned_m = nodes;
    double *ten = realloc(f->tension_n, sizeof(double) * (size_t)(n_nodes - 1));
    if (!ten) return -1;
    f->tension_n = ten;
    f->cap_nodes = n_nodes;
    return 0;
}

int gs_cable_frame_set(gs_cable_frame *f, int n_nodes, double t_s, const double *node_ned_m, const double *tension_n)
{
    if (reserve(f, n_nodes)) return -1;
    f->n_nodes = n_nodes;
    f->t_s = t_s;
    memmove(f->node_ned_m, node_ned_m, sizeof(double) * 3 * (size_t)n_nodes);
    memmove(f->tension_n, tension_n, sizeof(double) * (size_t)(n_nodes - 1));
    return 0;
}

static double lerp(double a, double b, double f) { return a + f * (b - a); }

/* The blend of two node sets with factor f (as gs_sample_lerp: f in [0, 1]). */
static int blend(gs_cable_frame *out, int n, const double *na, const double *ta, const double *nb, const double *tb,
                 double f, double t_s)
{
    if (reserve(out, n)) return -1;
    for (int i = 0; i < 3 * n; i++) out->node_ned_m[i] = lerp(na[i], nb[i], f);
    for (int i = 0; i < n - 1; i++) out->tension_n[i] = lerp(ta[i], tb[i], f);
    out->n_nodes = n;
    out->t_s = t_s;
    return 0;
}

static double clamp_fraction(double ta, double tb, double t)
{
    double span = tb - ta;
    double f = span > 0.0 ? (t - ta) / span : 0.0;
    return f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
}

int gs_cable_frame_lerp(gs_cable_frame *out, const gs_cable_frame *a, const gs_cable_frame *b, double t_s)
{
    if (a->n_nodes != b->n_nodes) return -1;
    double f = clamp_fraction(a->t_s, b->t_s, t_s);
    return blend(out, a->n_nodes, a->node_ned_m, a->tension_n, b->node_ned_m, b->tension_n, f, t_s);
}

int gs_cable_frame_at(gs_cable_frame *out, const gs_cable_record *rec, double t_s)
{
    if (!rec || rec->n_frames == 0 || rec->n_nodes < 2) return -1;
    /* the last frame at or before t (binary search: times increase) */
    size_t lo = 0, hi = rec->n_frames;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (rec->frame_t_s[mid] <= t_s)
            lo = mid;
        else
            hi = mid;
    }
    size_t b = lo + 1 < rec->n_frames ? lo + 1 : lo;
    double f = clamp_fraction(rec->frame_t_s[lo], rec->frame_t_s[b], t_s);
    return blend(out, rec->n_nodes, gs_cable_record_nodes(rec, lo), gs_cable_record_tensions(rec, lo),
                 gs_cable_record_nodes(rec, b), gs_cable_record_tensions(rec, b), f, t_s);
}

int gs_cable_line_subdivisions(int n_segments)
{
    if (n_segments < 1) return 1;
    int sub = (64 + n_segments - 1) / n_segments;
    return sub < 2 ? 2 : sub;
}

static double dist3(const double *a, const double *b)
{
    double d0 = b[0] - a[0], d1 = b[1] - a[1], d2 = b[2] - a[2];
    return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

/* Barry-Goldman evaluation of the Catmull-Rom segment p1-p2 with knots t0 <
 * t1 <= t < t2 < t3. */
static void catmull_rom(const double *p0, const double *p1, const double *p2, const double *p3, double t0, double t1,
                        double t2, double t3, double t, double *out)
{
    for (int c = 0; c < 3; c++) {
        double a1 = ((t1 - t) * p0[c] + (t - t0) * p1[c]) / (t1 - t0);
        double a2 = ((t2 - t) * p1[c] + (t - t1) * p2[c]) / (t2 - t1);
        double a3 = ((t3 - t) * p2[c] + (t - t2) * p3[c]) / (t3 - t2);
        double b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
        double b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
        out[c] = ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
    }
}

void gs_cable_centre_line(const double *node, int n_nodes, int sub, double *out)
{
    const double eps = 1e-6; /* m: closer nodes are one point */
    for (int i = 0; i + 1 < n_nodes; i++) {
        const double *p1 = node + 3 * i, *p2 = node + 3 * (i + 1);
        /* beyond the ends, the mirror image of the neighbouring node */
        double m0[3], m3[3];
        for (int c = 0; c < 3; c++) {
            m0[c] = 2.0 * p1[c] - p2[c];
            m3[c] = 2.0 * p2[c] - p1[c];
        }
        const double *p0 = i > 0 ? node + 3 * (i - 1) : m0;
        const double *p3 = i + 2 < n_nodes ? node + 3 * (i + 2) : m3;
        double d01 = dist3(p0, p1), d12 = dist3(p1, p2), d23 = dist3(p2, p3);
        if (d01 < eps) p0 = m0, d01 = d12;
        if (d23 < eps) p3 = m3, d23 = d12;
        /* centripetal knots: spacing the square root of the chord */
        double t0 = 0.0, t1 = sqrt(d01), t2 = t1 + sqrt(d12), t3 = t2 + sqrt(d23);
        double *o = out + 3 * (size_t)i * (size_t)sub;
        memcpy(o, p1, 3 * sizeof(double));
        for (int k = 1; k < sub; k++) {
            double u = (double)k / sub;
            if (d12 < eps || d01 < eps)
                for (int c = 0; c < 3; c++) o[3 * k + c] = lerp(p1[c], p2[c], u);
            else
                catmull_rom(p0, p1, p2, p3, t0, t1, t2, t3, t1 + u * (t2 - t1), o + 3 * k);
        }
    }
    memcpy(out + 3 * (size_t)(n_nodes - 1) * (size_t)sub, node + 3 * (size_t)(n_nodes - 1), 3 * sizeof(double));
}
