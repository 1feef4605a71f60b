/* bench_sweep: what `glidesim sweep` costs beyond the runs themselves.
 *  1. per-case overhead: N cases of one scene as a sweep on one process,
 *     against N bare `glidesim run`s of the same scenes one after another
 *     (the same work without the sweep: process start, load, run, write);
 *  2. speed-up of -j 2 over -j 1 on the same sweep;
 *  3. with --yangjiang, the shipped climate sweep
 *     (scenes/climate/yangjiang_2021_2022.yaml, 18 bins x 8 seeds x 600 s)
 *     with the spring, in full on -j 2 and on -j 1 (its speed-up), and a
 *     documented subset, one seed per bin x SUBSET_S s (18 cases), with the
 *     spring and with the lumped cable, each extrapolated to the full
 *     144 x 600 s by case count and simulated time (linear in both); the
 *     spring's measured full time checks the extrapolation.
 * Medians of REPEATS (part 3 runs once). Usage, from the source tree:
 *   build/bench/bench_sweep [--cases N] [--duration S] [--repeats R]
 *                           [--yangjiang] [--no-overhead] [--subset-s S]
 *                           [--glidesim PATH]
 * (default 16 cases of 200 s, 3 repeats; subset 100 s). --glidesim runs
 * another copy of the program (with its modules beside it), so a rebuild
 * during a long bench does not change what is measured. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define SCENE   "scenes/sweeps/base_B_straight.yaml"
#define CLIMATE "scenes/climate/yangjiang_2021_2022.yaml"

static const char *GLIDESIM = GLIDESIM_BINARY_DIR "/glidesim";

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double timed(const char *cmd)
{
    double t0 = now_s();
    if (system(cmd) != 0) {
        fprintf(stderr, "bench_sweep: failed: %s\n", cmd);
        exit(1);
    }
    return now_s() - t0;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* A sweep of n seeds of SCENE, duration s each, into a temporary file. */
static void write_sweep(const char *path, int n, double duration_s)
{
    FILE *f = fopen(path, "w");
    if (!f) exit(1);
    fprintf(f, "base: %s/" SCENE "\nset:\n  sim.duration_s: %g\nseeds: %d\n", GLIDESIM_SOURCE_DIR, duration_s, n);
    fclose(f);
}

static void bench_overhead(const char *tmp, int n, double duration, int repeats)
{
    char sweep[200], cmd[2000];
    snprintf(sweep, sizeof sweep, "%s/bench.yaml", tmp);
    write_sweep(sweep, n, duration);
    /* the seeds the sweep gives its cases, for the bare runs */
    snprintf(cmd, sizeof cmd,
             "%s sweep %s -o %s/seeds -q -j 2 && tail -n +2 %s/seeds/cases.csv | cut -d, -f2 > %s/seeds.txt", GLIDESIM,
             sweep, tmp, tmp, tmp);
    timed(cmd);

    double *bare = calloc((size_t)repeats, sizeof *bare), *j1 = calloc((size_t)repeats, sizeof *j1);
    double *j2 = calloc((size_t)repeats, sizeof *j2);
    for (int r = 0; r < repeats; r++) {
        snprintf(cmd, sizeof cmd,
                 "i=0; while read s; do %s run " SCENE " -q -o %s/bare/$i --set sim.duration_s=%g "
                 "--set sim.seed=$s || exit 1; i=$((i+1)); done < %s/seeds.txt; rm -rf %s/bare",
                 GLIDESIM, tmp, duration, tmp, tmp);
        bare[r] = timed(cmd);
        snprintf(cmd, sizeof cmd, "rm -rf %s/j1 && %s sweep %s -o %s/j1 -q -j 1", tmp, GLIDESIM, sweep, tmp);
        j1[r] = timed(cmd);
        snprintf(cmd, sizeof cmd, "rm -rf %s/j2 && %s sweep %s -o %s/j2 -q -j 2", tmp, GLIDESIM, sweep, tmp);
        j2[r] = timed(cmd);
    }
    double b = median(bare, repeats), s1 = median(j1, repeats), s2 = median(j2, repeats);
    printf("bench_sweep: %d cases of %s, %g s each, median of %d\n", n, SCENE, duration, repeats);
    printf("| what | wall |\n|---|---|\n");
    printf("| %d bare `glidesim run`s, one after another | %.2f s (%.3f s per case) |\n", n, b, b / n);
    printf("| `glidesim sweep -j 1` | %.2f s (%.3f s per case; overhead %+.1f %%) |\n", s1, s1 / n, 100 * (s1 - b) / b);
    printf("| `glidesim sweep -j 2` | %.2f s (speed-up over -j 1: %.2fx) |\n", s2, s1 / s2);
    free(bare);
    free(j1);
    free(j2);
    fflush(stdout);
}

/* The shipped climate sweep with its text changed: from -> to for each
 * pair (each must be found), base made absolute. */
static void write_climate_variant(const char *path, const char *const (*edits)[2], int n_edits)
{
    FILE *in = fopen(GLIDESIM_SOURCE_DIR "/" CLIMATE, "rb");
    if (!in) exit(1);
    static char text[65536], out[70000];
    size_t len = fread(text, 1, sizeof text - 1, in);
    fclose(in);
    text[len] = '\0';
    for (int e = 0; e < n_edits; e++) {
        char *at = strstr(text, edits[e][0]);
        if (!at) {
            fprintf(stderr, "bench_sweep: %s no longer holds '%s'\n", CLIMATE, edits[e][0]);
            exit(1);
        }
        *at = '\0';
        snprintf(out, sizeof out, "%s%s%s", text, edits[e][1], at + strlen(edits[e][0]));
        memcpy(text, out, sizeof text - 1);
        text[sizeof text - 1] = '\0';
    }
    FILE *f = fopen(path, "w");
    if (!f) exit(1);
    fputs(text, f);
    fclose(f);
}

static double sweep_time(const char *tmp, const char *sweep, const char *name, int jobs)
{
    char cmd[2000];
    snprintf(cmd, sizeof cmd, "%s sweep %s -o %s/%s -q -j %d > %s/%s.txt", GLIDESIM, sweep, tmp, name, jobs, tmp, name);
    return timed(cmd);
}

static void bench_yangjiang(const char *tmp, double subset_s)
{
    char sub_spring[300], sub_lumped[300], dur[80], abs_base[300], cmd[600];
    snprintf(abs_base, sizeof abs_base, "base: %s/scenes/climate/base_heading_20.yaml", GLIDESIM_SOURCE_DIR);
    snprintf(dur, sizeof dur, "  sim.duration_s: %g", subset_s);
    char lumped_dur[160];
    snprintf(lumped_dur, sizeof lumped_dur, "%s\n  vehicle.umbilical.model: lumped", dur);
    const char *const SPRING[][2] = {
        {"base: base_heading_20.yaml", abs_base}, {"  sim.duration_s: 600", dur}, {"\nseeds: 8", "\nseeds: 1"}};
    const char *const LUMPED[][2] = {
        {"base: base_heading_20.yaml", abs_base}, {"  sim.duration_s: 600", lumped_dur}, {"\nseeds: 8", "\nseeds: 1"}};
    snprintf(sub_spring, sizeof sub_spring, "%s/subset_spring.yaml", tmp);
    snprintf(sub_lumped, sizeof sub_lumped, "%s/subset_lumped.yaml", tmp);
    write_climate_variant(sub_spring, SPRING, 3);
    write_climate_variant(sub_lumped, LUMPED, 3);
    double scale = 144.0 / 18.0 * 600.0 / subset_s;
    printf("\nbench_sweep: " CLIMATE ", run once each\n| what | wall |\n|---|---|\n");
    double t2 = sweep_time(tmp, CLIMATE, "full_j2", 2);
    printf("| spring, 144 cases x 600 s, -j 2 | %.1f s (%.2f s per case) |\n", t2, t2 / 144);
    fflush(stdout);
    double ss = sweep_time(tmp, sub_spring, "subset_spring", 2);
    printf("| subset: 1 seed per bin x %g s (18 cases), spring, -j 2 | %.1f s -> x %.0f = %.0f s extrapolated "
           "(measured in full: %.0f s, ratio %.2f) |\n",
           subset_s, ss, scale, ss * scale, t2, ss * scale / t2);
    fflush(stdout);
    double sl = sweep_time(tmp, sub_lumped, "subset_lumped", 2);
    printf("| subset, lumped cable (N = 20), -j 2 | %.1f s -> x %.0f = %.0f s = %.1f h extrapolated for 144 x 600 s "
           "(%.1fx the spring's subset) |\n",
           sl, scale, sl * scale, sl * scale / 3600, sl / ss);
    fflush(stdout);
    double t1 = sweep_time(tmp, CLIMATE, "full_j1", 1);
    printf("| spring, 144 cases x 600 s, -j 1 | %.1f s; speed-up of -j 2: %.2fx |\n", t1, t1 / t2);
    fflush(stdout);
    snprintf(cmd, sizeof cmd,
             "cmp %s/full_j1/results.csv %s/full_j2/results.csv && cmp %s/full_j1/results.nc "
             "%s/full_j2/results.nc && echo '(-j 1 and -j 2: results.csv and results.nc identical)' "
             "&& cat %s/full_j2.txt",
             tmp, tmp, tmp, tmp, tmp);
    timed(cmd);
}

int main(int argc, char **argv)
{
    int n = 16, repeats = 3, yangjiang = 0, overhead = 1;
    double duration = 200, subset_s = 100;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--cases") && i + 1 < argc)
            n = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc)
            duration = atof(argv[++i]);
        else if (!strcmp(argv[i], "--repeats") && i + 1 < argc)
            repeats = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--yangjiang"))
            yangjiang = 1;
        else if (!strcmp(argv[i], "--no-overhead"))
            overhead = 0;
        else if (!strcmp(argv[i], "--subset-s") && i + 1 < argc)
            subset_s = atof(argv[++i]);
        else if (!strcmp(argv[i], "--glidesim") && i + 1 < argc)
            GLIDESIM = argv[++i];
        else {
            fprintf(stderr, "usage: bench_sweep [--cases N] [--duration S] [--repeats R] [--yangjiang] "
                            "[--no-overhead] [--subset-s S] [--glidesim PATH]\n");
            return 2;
        }
    }
    if (n < 2 || repeats < 1 || !(subset_s > 0)) return 2;
    char tmp[] = "/tmp/bench_sweep_XXXXXX";
    if (!mkdtemp(tmp)) return 1;
    if (overhead) bench_overhead(tmp, n, duration, repeats);
    if (yangjiang) bench_yangjiang(tmp, subset_s);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmp);
    timed(cmd);
    return 0;
}
