/* cmd_golden: `glidesim golden` checks rendered frames against the golden
 * baselines in tests/golden/<case>/ (scene.yaml, baseline.json, frame PNGs),
 * and `glidesim golden --update` remakes them on purpose. This file is the
 * command line and the update/check flow; rendering a case is golden_case.c,
 * baseline.json golden_baseline.c, the exact and tolerant comparisons and
 * failure artefacts golden_check.c.
 *
 * The path taken is printed: exact hashes when this machine's renderer
 * identity equals the baseline's, otherwise the tolerant comparison.
 * --mutate changes what is drawn on purpose (the check must then fail); it is
 * how the tests prove the scheme is not blind. See docs/visual-regression.md. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>

#include "commands.h"
#include "golden_check.h"

#ifndef GS_GOLDEN_HAVE_RENDER
int gs_cmd_golden(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "glidesim golden: this glidesim was built without the renderer\n");
    return 2;
}
#else

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define GOLDEN_MAX_CASES 64
#define GOLDEN_MAX_SETS  16

typedef struct golden_opts {
    int update, force_tolerant, require_exact, quiet;
    const char *dir, *out, *backend;
    gs_golden_mutation mutation;
    double move_cm;
    const char *sets[GOLDEN_MAX_SETS];
    int nsets;
    const char *cases[GOLDEN_MAX_CASES]; /* from the command line, or into found */
    int ncases;
    char found[GOLDEN_MAX_CASES][256]; /* case names listed from dir */
} golden_opts;

static void golden_usage(FILE *f)
{
    fprintf(f, "usage: glidesim golden [options] [CASE...]\n\n"
               "Renders each case of the golden directory (a folder with scene.yaml) and checks the\n"
               "frames against its baseline.json: exact hashes when the renderer identity matches,\n"
               "otherwise a tolerant pixel comparison with the reference PNGs.\n\n"
               "  --update               remake baseline.json and the reference PNGs (on purpose only)\n"
               "  --dir DIR              golden directory (default tests/golden)\n"
               "  --out DIR              where failing frames and diffs go (default golden-out)\n"
               "  --backend osmesa|egl   override the scenes' backend\n"
               "  --set key.path=value   override a scene key (repeatable)\n"
               "  --tolerant             take the tolerant path even when the identity matches\n"
               "  --exact                require exact hashes even when the identity differs\n"
               "                         (determinism checks: another backend or thread count)\n"
               "  --mutate KIND          draw something else on purpose, to prove the check fails:\n"
               "                         hide-umbilical | move-float | water-shift | frame-later\n"
               "  --move-cm CM           distance for move-float (default 5)\n"
               "  -q, --quiet            print failures and the summary only\n"
               "exit status: 0 all frames match, 1 a frame differs, 2 bad input or missing baseline\n");
}

/* ---- update and check ---- */

/* Renders the case as the options say; 2 (printed) on failure. */
static int render_case(const char *name, const golden_opts *o, gs_golden_frames *f)
{
    char scene[1200];
    gs_golden_case_path(scene, sizeof scene, o->dir, name, "scene.yaml");
    gs_golden_case_desc d = {.scene_path = scene,
                             .sets = o->sets,
                             .nsets = o->nsets,
                             .backend = o->backend,
                             .mutation = o->mutation,
                             .move_cm = o->move_cm};
    gs_error err = {0};
    if (gs_golden_case_render(f, &d, &err) == 0) return 0;
    gs_golden_print_error(&err);
    return 2;
}

static int case_update(const char *name, const golden_opts *o)
{
    char path[1200];
    gs_golden_frames f;
    if (render_case(name, o, &f)) return 2;
    gs_golden_case_path(path, sizeof path, o->dir, name, "baseline.json");
    gs_golden_baseline b;
    gs_golden_baseline_from_frames(&b, &f, gs_golden_tolerance_kept(path)); /* keep tuned tolerances */
    gs_error err = {0};
    int rc = gs_golden_baseline_save(&b, &f, o->dir, name, &err);
    gs_golden_frames_free(&f);
    if (rc) {
        gs_golden_print_error(&err);
        return 1;
    }
    printf("golden %s: baseline written (%d frames)\n", name, b.nframes);
    gs_golden_identity_print(&b.id, "identity");
    return 0;
}

/* The case's baseline; 2 (printed, with how to make it) when it cannot be read. */
static int load_baseline(const char *name, const golden_opts *o, gs_golden_baseline *b)
{
    char path[1200];
    gs_golden_case_path(path, sizeof path, o->dir, name, "scene.yaml");
    if (access(path, R_OK)) {
        fprintf(stderr, "glidesim golden: no case '%s': cannot read %s\n", name, path);
        return 2;
    }
    gs_golden_case_path(path, sizeof path, o->dir, name, "baseline.json");
    gs_error err = {0};
    if (gs_golden_baseline_load(b, path, &err) == 0) return 0;
    gs_golden_print_error(&err);
    fprintf(stderr, "glidesim golden: make it with: glidesim golden --update --dir %s %s\n", o->dir, name);
    return 2;
}

static const char *path_reason(const golden_opts *o, int same)
{
    if (o->require_exact) return "--exact given";
    if (!same) return "renderer identity differs from the baseline";
    return o->force_tolerant ? "identity matches, --tolerant given" : "renderer identity matches the baseline";
}

/* Prints which path is taken and why; 1 for the exact path. */
static int choose_path(const char *name, const golden_opts *o, const gs_golden_baseline *b, const gs_golden_frames *f)
{
    int same = gs_golden_identity_equal(&f->id, &b->id);
    int exact = o->require_exact || (same && !o->force_tolerant);
    printf("golden %s: %s path (%s)\n", name, exact ? "exact-hash" : "tolerant", path_reason(o, same));
    if (!same || !o->quiet) {
        gs_golden_identity_print(&b->id, "baseline");
        gs_golden_identity_print(&f->id, "this run");
    }
    return exact;
}

static int case_check(const char *name, const golden_opts *o)
{
    gs_golden_baseline b;
    gs_golden_frames f;
    if (load_baseline(name, o, &b) || render_case(name, o, &f)) return 2;
    gs_golden_check_desc d = {.dir = o->dir, .name = name, .out = o->out, .quiet = o->quiet};
    d.exact = choose_path(name, o, &b, &f);
    int rc = gs_golden_check_frames(&d, &b, &f);
    gs_golden_frames_free(&f);
    printf("golden %s: %s\n", name, rc ? "FAIL" : "pass");
    if (rc == 1 && !o->mutation)
        printf("  if the change is intended, look at the frames, then: glidesim golden --update --dir %s %s\n"
               "  and commit %s/%s with the change that explains it\n",
               o->dir, name, o->dir, name);
    return rc;
}

/* ---- command line ---- */

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Every folder of o->dir with a readable scene.yaml, sorted so that the
 * output order is stable. */
static int list_cases(golden_opts *o)
{
    DIR *d = opendir(o->dir);
    if (!d) {
        fprintf(stderr, "glidesim golden: cannot open %s: %s\n", o->dir, strerror(errno));
        return -1;
    }
    struct dirent *e;
    while ((e = readdir(d)) && o->ncases < GOLDEN_MAX_CASES) {
        char scene[1400];
        gs_golden_case_path(scene, sizeof scene, o->dir, e->d_name, "scene.yaml");
        if (e->d_name[0] == '.' || access(scene, R_OK)) continue;
        snprintf(o->found[o->ncases], sizeof o->found[0], "%s", e->d_name);
        o->cases[o->ncases] = o->found[o->ncases];
        o->ncases++;
    }
    closedir(d);
    qsort(o->cases, (size_t)o->ncases, sizeof o->cases[0], compare_names);
    if (o->ncases == 0) fprintf(stderr, "glidesim golden: no case (folder with scene.yaml) in %s\n", o->dir);
    return o->ncases ? 0 : -1;
}

static int parse_mutation(const char *s, gs_golden_mutation *m)
{
    if (gs_golden_mutation_parse(s, m) == 0) return 0;
    fprintf(stderr, "glidesim golden: --mutate: unknown '%s' (hide-umbilical, move-float, water-shift, frame-later)\n",
            s);
    return -1;
}

static int parse_move_cm(const char *s, double *cm)
{
    char *end;
    *cm = strtod(s, &end);
    if (end != s && !*end && fabs(*cm) <= 1000) return 0;
    fprintf(stderr, "glidesim golden: --move-cm: '%s' is not a distance in cm\n", s);
    return -1;
}

static int add_set(golden_opts *o, const char *v)
{
    if (o->nsets >= GOLDEN_MAX_SETS) {
        fprintf(stderr, "glidesim golden: at most %d --set\n", GOLDEN_MAX_SETS);
        return -1;
    }
    o->sets[o->nsets++] = v;
    return 0;
}

/* Options that take a value; -1 on error. */
static int parse_valued(golden_opts *o, const char *opt, const char *v)
{
    if (!strcmp(opt, "--dir"))
        o->dir = v;
    else if (!strcmp(opt, "--out"))
        o->out = v;
    else if (!strcmp(opt, "--backend"))
        o->backend = v;
    else if (!strcmp(opt, "--mutate"))
        return parse_mutation(v, &o->mutation);
    else if (!strcmp(opt, "--set"))
        return add_set(o, v);
    else if (!strcmp(opt, "--move-cm"))
        return parse_move_cm(v, &o->move_cm);
    else {
        fprintf(stderr, "glidesim golden: unknown option '%s'\n", opt);
        return -1;
    }
    return 0;
}

/* A flag option; 0 when opt is none. */
static int parse_flag(golden_opts *o, const char *opt)
{
    int *flag = !strcmp(opt, "--update")                        ? &o->update
                : !strcmp(opt, "--tolerant")                    ? &o->force_tolerant
                : !strcmp(opt, "--exact")                       ? &o->require_exact
                : !strcmp(opt, "--quiet") || !strcmp(opt, "-q") ? &o->quiet
                                                                : NULL;
    if (flag) *flag = 1;
    return flag != NULL;
}

/* A baseline is made from the case's scene.yaml as it is. */
static int check_update_alone(const golden_opts *o)
{
    if (!o->update || !(o->mutation || o->force_tolerant || o->require_exact || o->nsets)) return 0;
    fprintf(stderr, "glidesim golden: --update cannot be combined with --mutate, --set, --tolerant or --exact "
                    "(a baseline is made from the case's scene.yaml as it is)\n");
    return -1;
}

/* 0 parsed, 1 help, -1 error. */
static int parse_golden_args(int argc, char **argv, golden_opts *o)
{
    memset(o, 0, sizeof *o);
    o->dir = "tests/golden";
    o->out = "golden-out";
    o->move_cm = 5;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) return 1;
        if (parse_flag(o, a)) continue;
        if (!strncmp(a, "--", 2)) {
            if (i + 1 >= argc) {
                fprintf(stderr, "glidesim golden: %s needs a value\n", a);
                return -1;
            }
            if (parse_valued(o, a, argv[++i])) return -1;
        } else if (a[0] == '-') {
            fprintf(stderr, "glidesim golden: unknown option '%s' (see glidesim golden --help)\n", a);
            return -1;
        } else if (o->ncases < GOLDEN_MAX_CASES) {
            o->cases[o->ncases++] = a;
        }
    }
    return check_update_alone(o);
}

int gs_cmd_golden(int argc, char **argv)
{
    golden_opts o;
    int p = parse_golden_args(argc, argv, &o);
    if (p) {
        golden_usage(p > 0 ? stdout : stderr);
        return p > 0 ? 0 : 2;
    }
    if (o.ncases == 0 && list_cases(&o)) return 2;
    int worst = 0, failed = 0;
    for (int i = 0; i < o.ncases; i++) {
        int rc = o.update ? case_update(o.cases[i], &o) : case_check(o.cases[i], &o);
        if (rc) failed++;
        if (rc > worst) worst = rc;
    }
    if (!o.update) printf("golden: %d of %d cases pass\n", o.ncases - failed, o.ncases);
    return worst;
}

#endif /* GS_GOLDEN_HAVE_RENDER */
