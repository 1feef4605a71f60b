/* bench_sim: how fast the simulator runs — condition-B turning (200 s, dt
 * 0.01 s, RK4) at 128 and 256 wave components: wall time of the run (sea and
 * tables built beforehand, and separately), RK4 steps per second and the
 * real-time factor, as the median of several runs on one core.
 * Usage: bench_sim [SCENE] [REPEATS]  (default scenes/paper/turning_B.yaml, 7) */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scene.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int bench(const char *path, int components, int repeats)
{
    char set[64];
    snprintf(set, sizeof set, "sea.components=%d", components);
    const char *sets[] = {set};
    gs_scene sc;
    gs_error err;
    if (gs_scene_load(&sc, path, sets, 1, &err)) {
        char msg[1024];
        gs_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "bench_sim: %s\n", msg);
        return 2;
    }
    double run_s[64], make_s[64];
    long steps = 0;
    for (int k = 0; k < repeats; k++) {
        double t0 = now_s();
        gs_sim *sim = gs_sim_make(&sc.sim, &err);
        double t1 = now_s();
        gs_record rec;
        gs_record_init(&rec);
        if (!sim || gs_sim_run(sim, &rec, NULL, NULL, &err)) {
            fprintf(stderr, "bench_sim: run failed: %s\n", err.message);
            return 1;
        }
        double t2 = now_s();
        steps = gs_sim_step_count(sim);
        make_s[k] = t1 - t0;
        run_s[k] = t2 - t1;
        gs_record_free(&rec);
        gs_sim_free(sim);
    }
    qsort(run_s, (size_t)repeats, sizeof(double), cmp);
    qsort(make_s, (size_t)repeats, sizeof(double), cmp);
    double run = run_s[repeats / 2], make = make_s[repeats / 2];
    printf("%-34s N=%4d  setup %7.1f ms  run %7.1f ms (min %.1f, max %.1f)  %9.0f steps/s  real-time x%.0f\n", path,
           components, make * 1e3, run * 1e3, run_s[0] * 1e3, run_s[repeats - 1] * 1e3, steps / run,
           sc.sim.duration_s / (run + make));
    gs_scene_free(&sc);
    return 0;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "scenes/paper/turning_B.yaml";
    int repeats = argc > 2 ? atoi(argv[2]) : 7;
    if (repeats < 1 || repeats > 64) repeats = 7;
    int rc = bench(path, 128, repeats);
    if (!rc) rc = bench(path, 256, repeats);
    return rc;
}
