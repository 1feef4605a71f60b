/* cmd_plot: `glidesim plot RUN_DIR... --figure NAME -o FILE` - one
 * journal-style figure from one or more run folders (plot/plot.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cable_load.h"
#include "commands.h"
#include "plot_args.h"
#include "plot.h"

static void plot_usage(FILE *f)
{
    fprintf(f, "usage: glidesim plot RUN_DIR [RUN_DIR...] --figure NAME -o FILE.{png,svg,pdf}\n"
               "                     [--label L]... [--body sg|sf|both] [--time T0:T1]\n"
               "                     [--size WxH] [--dpi N] [--title T]\n\n"
               "Draws one figure from run folders written by `glidesim run` (timeseries.csv,\n"
               "summary.json; the umbilical-* figures, tension-exceedance and rainflow also\n"
               "umbilical.nc: for a spring run, run it with --set output.umbilical_nc=always).\n"
               "Several folders are overlaid with a legend (the kymograph\n"
               "shows one run).\n\n"
               "  --figure NAME  one of:");
    for (int i = 0; i < GS_FIG_COUNT; i++) fprintf(f, " %s", gs_plot_figure_name((gs_plot_figure)i));
    fprintf(f, "\n                 and from a sweep folder (glidesim sweep): speed-map (Hs x period\n"
               "                 heat map of a scatter sweep), speed-polar (speed against the relative\n"
               "                 wave direction), sweep-scatter [--x KEY] [--y COLUMN] (any result\n"
               "                 against any varied key; default the first key and sg_speed_mean_m_s),\n"
               "                 slack-map and tension-map (as speed-map, for the slack fraction and\n"
               "                 the maximum tension), climate-months (the expected speed per month)");
    fprintf(f, "\n  -o FILE        output; the extension picks PNG, SVG or PDF\n"
               "  --label L      legend label of the next run folder, in order (default: folder name)\n"
               "  --body B       sg, sf or both (default both: SF and SG where both apply)\n"
               "  --time T0:T1   only the samples from T0 to T1 seconds (e.g. 0:100, the paper's Figure 8)\n"
               "  --size WxH     figure size in mm (default 160x100)\n"
               "  --dpi N        PNG resolution (default 200)\n"
               "  --title T      title above the plot (default none)\n\n"
               "exit status: 0 success, 1 cannot write, 2 bad input\n");
}

static int bad(const char *fmt, const char *arg)
{
    fprintf(stderr, "glidesim plot: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see glidesim plot --help)\n");
    return 2;
}

static int parse_window(const char *s, double *t0, double *t1)
{
    char *end;
    *t0 = strtod(s, &end);
    if (end == s || *end != ':') return -1;
    const char *p = end + 1;
    *t1 = strtod(p, &end);
    if (end == p || *end != '\0') return -1;
    return (*t1 > *t0 && *t0 > -1e9 && *t1 < 1e9) ? 0 : -1;
}

typedef struct plot_args {
    const char *dirs[GS_PLOT_RUNS_MAX];
    const char *labels[GS_PLOT_RUNS_MAX];
    int n_dirs, n_labels;
    int figure;
    const char *out, *title;
    gs_plot_body body;
    int window;
    double t0_s, t1_s;
    gs_plot_file_desc file;
} plot_args;

static int need_value(int i, int argc, const char *opt)
{
    if (i + 1 < argc) return 0;
    return bad("option %s needs a value", opt);
}

static int parse_args(int argc, char **argv, plot_args *a)
{
    memset(a, 0, sizeof *a);
    a->figure = -1;
    const char *figure = NULL;
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i];
        if (!strcmp(o, "--figure") || !strcmp(o, "-o") || !strcmp(o, "--label") || !strcmp(o, "--size") ||
            !strcmp(o, "--dpi") || !strcmp(o, "--title") || !strcmp(o, "--body") || !strcmp(o, "--time")) {
            if (need_value(i, argc, o)) return 2;
            const char *v = argv[++i];
            if (!strcmp(o, "--figure"))
                figure = v;
            else if (!strcmp(o, "-o"))
                a->out = v;
            else if (!strcmp(o, "--title"))
                a->title = v;
            else if (!strcmp(o, "--time")) {
                if (parse_window(v, &a->t0_s, &a->t1_s))
                    return bad("--time '%s': expected T0:T1 in seconds with T0 < T1 (e.g. 0:100)", v);
                a->window = 1;
            } else if (!strcmp(o, "--body")) {
                if (!strcmp(v, "sg"))
                    a->body = GS_PLOT_BODY_SG;
                else if (!strcmp(v, "sf"))
                    a->body = GS_PLOT_BODY_SF;
                else if (!strcmp(v, "both"))
                    a->body = GS_PLOT_BODY_BOTH;
                else
                    return bad("--body '%s': expected sg, sf or both", v);
            } else if (!strcmp(o, "--label")) {
                if (a->n_labels >= GS_PLOT_RUNS_MAX) return bad("more than %s labels", "8");
                a->labels[a->n_labels++] = v;
            } else if (!strcmp(o, "--size")) {
                if (gs_plot_parse_size(v, &a->file.width_mm, &a->file.height_mm))
                    return bad("--size '%s': expected WxH in mm, each 20..2000 (e.g. 160x100)", v);
            } else {
                if (gs_plot_parse_dpi(v, &a->file.dpi)) return bad("--dpi '%s': expected a number from 30 to 2400", v);
            }
        } else if (o[0] == '-' && o[1] != '\0') {
            return bad("unknown option '%s'", o);
        } else {
            if (a->n_dirs >= GS_PLOT_RUNS_MAX) return bad("at most %s run folders per figure", "8");
            a->dirs[a->n_dirs++] = o;
        }
    }
    if (a->n_dirs == 0) return bad("%s", "no run folder given");
    if (!figure) return bad("%s", "--figure NAME is required");
    a->figure = gs_plot_figure_from_name(figure);
    if (a->figure < 0) {
        fprintf(stderr, "glidesim plot: unknown figure '%s'; valid figures:", figure);
        for (int i = 0; i < GS_FIG_COUNT; i++) fprintf(stderr, " %s", gs_plot_figure_name((gs_plot_figure)i));
        fprintf(stderr, "\n");
        return 2;
    }
    if (!a->out) return bad("%s", "-o FILE is required");
    if (a->n_labels > a->n_dirs) return bad("%s", "more --label options than run folders");
    return gs_plot_check_png_size(a->out, &a->file);
}

static int report(const gs_error *err)
{
    char msg[1400];
    gs_error_format(err, msg, sizeof msg);
    fprintf(stderr, "glidesim plot: %s\n", msg);
    return err->kind == GS_ERR_INPUT ? 2 : 1;
}

int gs_cmd_plot(int argc, char **argv)
{
    if (gs_cmd_plot_sweep_is(argc, argv)) return gs_cmd_plot_sweep(argc, argv); /* app/cmd_plot_sweep.c */
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            plot_usage(stdout);
            return 0;
        }
    plot_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc) return rc;
    gs_run_data *runs = calloc((size_t)a.n_dirs, sizeof *runs);
    const gs_run_data *ptrs[GS_PLOT_RUNS_MAX];
    if (!runs) return 1;
    gs_error err = {0};
    int loaded = 0;
    /* the umbilical figures draw from umbilical.nc as well */
    int cable = gs_plot_figure_needs_cable((gs_plot_figure)a.figure);
    gs_cable_record cables[GS_PLOT_RUNS_MAX];
    memset(cables, 0, sizeof cables);
    for (; loaded < a.n_dirs && rc == 0; loaded++) {
        if (gs_run_data_load(&runs[loaded], a.dirs[loaded], &err) ||
            (cable && gs_cable_load_run(a.dirs[loaded], &cables[loaded], &err)))
            rc = report(&err);
        if (cable) runs[loaded].cable = &cables[loaded];
        ptrs[loaded] = &runs[loaded];
    }
    if (rc == 0) {
        gs_plot_desc d = {
            .figure = (gs_plot_figure)a.figure,
            .runs = ptrs,
            .n_runs = a.n_dirs,
            .labels = a.labels,
            .title = a.title,
            .body = a.body,
            .window = a.window,
            .t_min_s = a.t0_s,
            .t_max_s = a.t1_s,
        };
        if (gs_plot_write(a.out, &a.file, &d, &err)) rc = report(&err);
    }
    for (int i = 0; i < loaded; i++) {
        gs_run_data_free(&runs[i]);
        gs_cable_record_free(&cables[i]);
    }
    free(runs);
    gs_plot_shutdown();
    return rc;
}
