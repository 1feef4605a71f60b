/* bench_sweep: what `glidesim sweep` costs beyond the runs themselves.
 *  1. per-case overhead: N cases of one scene as a sweep on one process,
 *     against N bare `glidesim run`s of the same scenes one after another
 *     (the same work without the sweep: process start, load, run, write);
 *  2. speed-up of -j 2 over -j 1 on the same sweep;
 *  3. with --yangjiang, the wall time of the shipped climate sweep
 *     (scenes/climate/yangjiang_2021_2022.yaml, 18 bins x 8 seeds x 600 s)
 *     on -j 2, and its table.
 * Medians of REPEATS. Usage, from the source tree:
 *   build/bench/bench_sweep [--cases N] [--duration S] [--repeats R] [--yangjiang]
 * (default 16 cases of 200 s, 3 repeats). Needs build/glidesim. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define GLIDESIM GLIDESIM_BINARY_DIR "/glidesim"
#define SCENE    "scenes/sweeps/base_B_straight.yaml"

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

int main(int argc, char **argv)
{
    int n = 16, repeats = 3, yangjiang = 0;
    double duration = 200;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--cases") && i + 1 < argc)
            n = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc)
            duration = atof(argv[++i]);
        else if (!strcmp(argv[i], "--repeats") && i + 1 < argc)
            repeats = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--yangjiang"))
            yangjiang = 1;
        else {
            fprintf(stderr, "usage: bench_sweep [--cases N] [--duration S] [--repeats R] [--yangjiang]\n");
            return 2;
        }
    }
    if (n < 2 || repeats < 1) return 2;
    char tmp[] = "/tmp/bench_sweep_XXXXXX";
    if (!mkdtemp(tmp)) return 1;
    char sweep[200], cmd[2000];
    snprintf(sweep, sizeof sweep, "%s/bench.yaml", tmp);
    write_sweep(sweep, n, duration);
    /* the seeds the sweep gives its cases, for the bare runs */
    snprintf(cmd, sizeof cmd,
             GLIDESIM " sweep %s -o %s/seeds -q -j 2 && tail -n +2 %s/seeds/cases.csv | cut -d, -f2 > %s/seeds.txt",
             sweep, tmp, tmp, tmp);
    timed(cmd);

    double *bare = calloc((size_t)repeats, sizeof *bare), *j1 = calloc((size_t)repeats, sizeof *j1);
    double *j2 = calloc((size_t)repeats, sizeof *j2);
    for (int r = 0; r < repeats; r++) {
        snprintf(cmd, sizeof cmd,
                 "i=0; while read s; do " GLIDESIM " run " SCENE " -q -o %s/bare/$i --set sim.duration_s=%g "
                 "--set sim.seed=$s || exit 1; i=$((i+1)); done < %s/seeds.txt; rm -rf %s/bare",
                 tmp, duration, tmp, tmp);
        bare[r] = timed(cmd);
        snprintf(cmd, sizeof cmd, "rm -rf %s/j1 && " GLIDESIM " sweep %s -o %s/j1 -q -j 1", tmp, sweep, tmp);
        j1[r] = timed(cmd);
        snprintf(cmd, sizeof cmd, "rm -rf %s/j2 && " GLIDESIM " sweep %s -o %s/j2 -q -j 2", tmp, sweep, tmp);
        j2[r] = timed(cmd);
    }
    double b = median(bare, repeats), s1 = median(j1, repeats), s2 = median(j2, repeats);
    printf("bench_sweep: %d cases of %s, %g s each, median of %d\n", n, SCENE, duration, repeats);
    printf("| what | wall |\n|---|---|\n");
    printf("| %d bare `glidesim run`s, one after another | %.2f s (%.3f s per case) |\n", n, b, b / n);
    printf("| `glidesim sweep -j 1` | %.2f s (%.3f s per case; overhead %+.1f %%) |\n", s1, s1 / n, 100 * (s1 - b) / b);
    printf("| `glidesim sweep -j 2` | %.2f s (speed-up over -j 1: %.2fx) |\n", s2, s1 / s2);
    if (yangjiang) {
        snprintf(cmd, sizeof cmd,
                 GLIDESIM " sweep scenes/climate/yangjiang_2021_2022.yaml -o %s/yangjiang -q -j 2 > %s/table.txt", tmp,
                 tmp);
        double y = timed(cmd);
        printf("| Yangjiang climate sweep (144 cases x 600 s), -j 2 | %.1f s |\n", y);
        snprintf(cmd, sizeof cmd, "cat %s/table.txt", tmp);
        timed(cmd);
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmp);
    timed(cmd);
    free(bare);
    free(j1);
    free(j2);
    return 0;
}
