/* validation: running the paper's scenes over seeds and tabulating them
 * beside the paper; see validation.h. */
#include "validation.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../scene/scene.h"
#include "../sim/constants.h"
#include "../sim/metrics.h"

const gs_paper_turning GS_PAPER_TABLE6[GS_VAL_CONDITIONS][GS_VAL_PHASES] = {
    {{0.162, 0.084, 0.057, 0.026, -0.055, 0.025}, {0.155, 0.080, -0.083, 0.043, 0.059, 0.034}},
    {{0.329, 0.209, 0.110, 0.083, -0.109, 0.062}, {0.309, 0.213, -0.165, 0.132, 0.116, 0.076}},
    {{0.323, 0.208, 0.109, 0.083, -0.109, 0.085}, {0.298, 0.223, -0.164, 0.134, 0.104, 0.093}},
    {{0.330, 0.224, 0.110, 0.083, -0.111, 0.096}, {0.316, 0.213, -0.166, 0.129, 0.098, 0.097}},
};
const double GS_PAPER_TABLE7[GS_VAL_CONDITIONS][3] = {
    {1.11, 1.06, 0.011}, {1.61, 1.30, 0.044}, {1.65, 1.33, 0.044}, {1.67, 1.33, 0.048}};
const double GS_PAPER_LONGITUDINAL_U = 0.161;

static const char COND[GS_VAL_CONDITIONS] = {'A', 'B', 'C', 'D'};

/* Accumulates one value per seed. */
typedef struct seeds_acc {
    double x[GS_VAL_SEEDS_MAX];
    int n;
} seeds_acc;

static gs_val_stat stat_of(const seeds_acc *a)
{
    gs_val_stat s = {NAN, NAN};
    if (a->n == 0) return s;
    double m = 0.0, v = 0.0;
    for (int i = 0; i < a->n; i++) m += a->x[i];
    m /= a->n;
    for (int i = 0; i < a->n; i++) v += (a->x[i] - m) * (a->x[i] - m);
    s.mean = m;
    s.spread = a->n > 1 ? sqrt(v / (a->n - 1)) : 0.0;
    return s;
}

static void push(seeds_acc *a, double x) { a->x[a->n++] = x; }

/* The caller's progress and where the validation is, for the runs' own
 * progress callback (so that a stop request ends a run, not only the next). */
typedef struct val_progress {
    gs_val_progress_fn fn;
    void *user;
    int done, total;
    const char *what;
} val_progress;

static int on_sim_progress(void *user, double t_s, double duration_s)
{
    (void)t_s;
    (void)duration_s;
    const val_progress *p = user;
    return p->fn(p->user, p->done, p->total, p->what);
}

/* Loads scene_dir/name.yaml with sim.seed = seed, runs it, computes metrics. */
static int run_one(const char *scene_dir, const char *name, int seed, gs_metrics *m, gs_record *rec, val_progress *vp,
                   gs_error *err)
{
    char path[1024], set[64];
    snprintf(path, sizeof path, "%s/%s.yaml", scene_dir, name);
    snprintf(set, sizeof set, "sim.seed=%d", seed);
    const char *sets[] = {set};
    gs_scene sc;
    if (gs_scene_load(&sc, path, sets, 1, err)) return -1;
    gs_sim *sim = gs_sim_make(&sc.sim, err);
    int rc = -1;
    if (sim) {
        gs_record_init(rec);
        vp->what = name;
        rc = vp->fn && vp->fn(vp->user, vp->done, vp->total, name)
                 ? gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "run interrupted")
                 : gs_sim_run(sim, rec, vp->fn ? on_sim_progress : NULL, vp, err);
        if (!rc)
            gs_metrics_compute(rec, gs_sim_get_desc(sim), m);
        else
            gs_record_free(rec);
        gs_sim_free(sim);
    }
    gs_scene_free(&sc);
    return rc;
}

static void centroid(const gs_record *rec, double *n, double *e)
{
    double sn = 0.0, se = 0.0;
    for (size_t i = 0; i < rec->n; i++) {
        sn += rec->samples[i].sg.north_m;
        se += rec->samples[i].sg.east_m;
    }
    *n = sn / (double)rec->n;
    *e = se / (double)rec->n;
}

typedef struct turning_acc {
    seeds_acc u_mean, u_std, r_mean, r_std, v_mean, v_std, radius;
} turning_acc;

typedef struct all_acc {
    seeds_acc lon_u, lon_slack;
    turning_acc turn[GS_VAL_CONDITIONS][GS_VAL_PHASES];
    seeds_acc cn[GS_VAL_CONDITIONS], ce[GS_VAL_CONDITIONS], slack[GS_VAL_CONDITIONS], tmax[GS_VAL_CONDITIONS];
    seeds_acc sf_mae[GS_VAL_CONDITIONS], sg_mae[GS_VAL_CONDITIONS], mv[GS_VAL_CONDITIONS], hs[GS_VAL_CONDITIONS];
    seeds_acc sf_set[GS_VAL_CONDITIONS], sg_set[GS_VAL_CONDITIONS];
} all_acc;

static void add_turning(all_acc *a, int c, const gs_metrics *m, const gs_record *rec)
{
    for (int p = 0; p < GS_VAL_PHASES && p < m->n_phases; p++) {
        const gs_moments *g = &m->phases[p].sg;
        turning_acc *t = &a->turn[c][p];
        push(&t->u_mean, g->u_mean_m_s);
        push(&t->u_std, g->u_std_m_s);
        push(&t->r_mean, g->r_mean_rad_s);
        push(&t->r_std, g->r_std_rad_s);
        push(&t->v_mean, g->v_mean_m_s);
        push(&t->v_std, g->v_std_m_s);
        push(&t->radius, fabs(g->u_mean_m_s / g->r_mean_rad_s));
    }
    double n, e;
    centroid(rec, &n, &e);
    push(&a->cn[c], n);
    push(&a->ce[c], e);
    push(&a->slack[c], m->slack_fraction);
    push(&a->tmax[c], m->tension_max_n);
    push(&a->hs[c], m->hs_realised_m);
}

static void finish(gs_validation *v, const all_acc *a)
{
    v->longitudinal_u = stat_of(&a->lon_u);
    v->longitudinal_slack = stat_of(&a->lon_slack);
    for (int c = 0; c < GS_VAL_CONDITIONS; c++) {
        for (int p = 0; p < GS_VAL_PHASES; p++) {
            const turning_acc *t = &a->turn[c][p];
            gs_val_turning *o = &v->turning[c][p];
            o->rudder_deg = p == 0 ? 20.0 : -50.0;
            o->u_mean = stat_of(&t->u_mean);
            o->u_std = stat_of(&t->u_std);
            o->r_mean = stat_of(&t->r_mean);
            o->r_std = stat_of(&t->r_std);
            o->v_mean = stat_of(&t->v_mean);
            o->v_std = stat_of(&t->v_std);
            o->radius_m = stat_of(&t->radius);
        }
        v->centroid_north_m[c] = stat_of(&a->cn[c]);
        v->centroid_east_m[c] = stat_of(&a->ce[c]);
        v->turning_slack[c] = stat_of(&a->slack[c]);
        v->turning_tmax_n[c] = stat_of(&a->tmax[c]);
        v->hs_realised[c] = stat_of(&a->hs[c]);
        v->heading[c].sf_mae_deg = stat_of(&a->sf_mae[c]);
        v->heading[c].sg_mae_deg = stat_of(&a->sg_mae[c]);
        v->heading[c].mv_deg = stat_of(&a->mv[c]);
        v->heading[c].sf_mae_settled_deg = stat_of(&a->sf_set[c]);
        v->heading[c].sg_mae_settled_deg = stat_of(&a->sg_set[c]);
    }
}

/* Runs one seed of every paper scene into a; counts the runs in vp->done. */
static int run_seed(const char *scene_dir, int s, all_acc *a, val_progress *vp, gs_error *err)
{
    gs_metrics m;
    gs_record rec;
    char name[64];
    if (run_one(scene_dir, "longitudinal_A", s, &m, &rec, vp, err)) return -1;
    push(&a->lon_u, m.sg_speed_mean_m_s);
    push(&a->lon_slack, m.slack_fraction);
    gs_record_free(&rec);
    vp->done++;
    for (int c = 0; c < GS_VAL_CONDITIONS; c++) {
        snprintf(name, sizeof name, "turning_%c", COND[c]);
        if (run_one(scene_dir, name, s, &m, &rec, vp, err)) return -1;
        add_turning(a, c, &m, &rec);
        gs_record_free(&rec);
        vp->done++;
        snprintf(name, sizeof name, "heading_%c", COND[c]);
        if (run_one(scene_dir, name, s, &m, &rec, vp, err)) return -1;
        push(&a->sf_mae[c], m.sf_mae_rad / GS_DEG);
        push(&a->sg_mae[c], m.sg_mae_rad / GS_DEG);
        push(&a->mv[c], m.rudder_mv_rad / GS_DEG);
        push(&a->sf_set[c], m.sf_mae_settled_rad / GS_DEG);
        push(&a->sg_set[c], m.sg_mae_settled_rad / GS_DEG);
        gs_record_free(&rec);
        vp->done++;
    }
    return 0;
}

int gs_validation_run(gs_validation *v, const char *scene_dir, int seeds, gs_val_progress_fn progress, void *user,
                      gs_error *err)
{
    memset(v, 0, sizeof *v);
    if (seeds < 1 || seeds > GS_VAL_SEEDS_MAX)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "--seeds", "must be 1..%d", GS_VAL_SEEDS_MAX);
    all_acc *a = calloc(1, sizeof *a); /* ~50 KB of per-seed values */
    if (!a) return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
    v->seeds = seeds;
    val_progress vp = {.fn = progress, .user = user, .total = seeds * (1 + 2 * GS_VAL_CONDITIONS)};
    int rc = 0;
    for (int s = 1; s <= seeds && !rc; s++) rc = run_seed(scene_dir, s, a, &vp, err);
    if (!rc) {
        if (progress) progress(user, vp.done, vp.total, "done");
        finish(v, a);
    }
    free(a);
    return rc;
}

static void cell(FILE *f, gs_val_stat s, const char *fmt)
{
    fprintf(f, " ");
    fprintf(f, fmt, s.mean);
    fprintf(f, " ± ");
    fprintf(f, fmt, s.spread);
    fprintf(f, " |");
}

static void write_table6(const gs_validation *v, FILE *f)
{
    fprintf(f,
            "### Table 6: turning motion of the SG (rudder +20° for 0–100 s, −50° for 100–200 s)\n\n"
            "Yaw rate in rad/s (the paper's column header says deg/s; see docs/model.md). "
            "Ours: mean ± spread over %d seed%s; paper in brackets.\n\n",
            v->seeds, v->seeds == 1 ? "" : "s");
    fprintf(
        f,
        "| cond. | rudder | u mean (m/s) | u std | r mean (rad/s) | r std | v mean (m/s) | v std | radius u/r (m) |\n"
        "|---|---|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < GS_VAL_CONDITIONS; c++)
        for (int p = 0; p < GS_VAL_PHASES; p++) {
            const gs_val_turning *t = &v->turning[c][p];
            const gs_paper_turning *q = &GS_PAPER_TABLE6[c][p];
            fprintf(f, "| %c | %+.0f° |", COND[c], t->rudder_deg);
            fprintf(f, " %.3f ± %.3f [%.3f] |", t->u_mean.mean, t->u_mean.spread, q->u_mean);
            fprintf(f, " %.3f [%.3f] |", t->u_std.mean, q->u_std);
            fprintf(f, " %+.3f ± %.3f [%+.3f] |", t->r_mean.mean, t->r_mean.spread, q->r_mean);
            fprintf(f, " %.3f [%.3f] |", t->r_std.mean, q->r_std);
            fprintf(f, " %+.3f ± %.3f [%+.3f] |", t->v_mean.mean, t->v_mean.spread, q->v_mean);
            fprintf(f, " %.3f [%.3f] |", t->v_std.mean, q->v_std);
            fprintf(f, " %.2f [%.2f] |\n", t->radius_m.mean, fabs(q->u_mean / q->r_mean));
        }
}

static void write_table7(const gs_validation *v, FILE *f)
{
    fprintf(f, "\n### Table 7: heading control (PID on the SG heading, target 20°, 200 s)\n\n"
               "MAE over the whole run (0–200 s, including the initial turn from 0° to 20°); MV = mean "
               "|Δδ| per control sample (0.01 s). Paper in brackets.\n\n");
    fprintf(f,
            "| cond. | SF MAE (deg) | SG MAE (deg) | rudder MV (deg) | SF / SG MAE for t ≥ %.0f s |\n"
            "|---|---|---|---|---|\n",
            GS_METRICS_SETTLE_S);
    for (int c = 0; c < GS_VAL_CONDITIONS; c++) {
        const gs_val_heading *h = &v->heading[c];
        fprintf(f, "| %c | %.2f ± %.2f [%.2f] | %.2f ± %.2f [%.2f] | %.4f ± %.4f [%.3f] | %.2f / %.2f |\n", COND[c],
                h->sf_mae_deg.mean, h->sf_mae_deg.spread, GS_PAPER_TABLE7[c][0], h->sg_mae_deg.mean,
                h->sg_mae_deg.spread, GS_PAPER_TABLE7[c][1], h->mv_deg.mean, h->mv_deg.spread, GS_PAPER_TABLE7[c][2],
                h->sf_mae_settled_deg.mean, h->sg_mae_settled_deg.mean);
    }
}

static void write_derived(const gs_validation *v, FILE *f)
{
    const gs_val_turning *A = v->turning[0], *B = v->turning[1];
    fprintf(f, "\n### Derived checks\n\n| quantity | ours | paper |\n|---|---|---|\n");
    fprintf(f, "| longitudinal SG speed, condition A, rudder 0 (m/s) |");
    cell(f, v->longitudinal_u, "%.3f");
    fprintf(f, " %.3f |\n", GS_PAPER_LONGITUDINAL_U);
    fprintf(f, "| B/A speed ratio, rudder +20° | %.2f | %.2f |\n", B[0].u_mean.mean / A[0].u_mean.mean,
            GS_PAPER_TABLE6[1][0].u_mean / GS_PAPER_TABLE6[0][0].u_mean);
    fprintf(f, "| turning radius +20°, A / B (m) | %.2f / %.2f | 2.84 / 2.99 |\n", A[0].radius_m.mean,
            B[0].radius_m.mean);
    fprintf(f, "| turning radius −50°, A / B (m) | %.2f / %.2f | 1.87 / 1.87 |\n", A[1].radius_m.mean,
            B[1].radius_m.mean);
    for (int c = 0; c < GS_VAL_CONDITIONS; c++) {
        fprintf(f, "| trajectory centroid %c (ξ, η) (m) | (%+.1f, %+.1f) | %s |\n", COND[c],
                v->centroid_north_m[c].mean, v->centroid_east_m[c].mean,
                c == 2   ? "stretched along ξ"
                : c == 3 ? "stretched along η"
                         : "near-circular loops");
    }
    for (int c = 0; c < GS_VAL_CONDITIONS; c++)
        fprintf(f, "| umbilical slack fraction / max tension, turning %c | %.2f / %.0f N | \"remains in tension\" |\n",
                COND[c], v->turning_slack[c].mean, v->turning_tmax_n[c].mean);
    fprintf(f, "| realised Hs, turning A / B (m) | %.3f / %.3f | 0.5 / 1.25 (target) |\n", v->hs_realised[0].mean,
            v->hs_realised[1].mean);
}

void gs_validation_write_markdown(const gs_validation *v, FILE *f)
{
    write_table6(v, f);
    write_table7(v, f);
    write_derived(v, f);
}
