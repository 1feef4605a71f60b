/* bench_cable: what the lumped-mass umbilical costs — condition-B turning
 * (scenes/paper/turning_B.yaml, 200 s, dt 0.01 s) with the spring and with
 * the lumped cable at N = 10, 20, 40 segments: wall and CPU time of the run
 * (sea and tables built beforehand) and the real-time factor, median of
 * REPEATS runs on one core. The CPU time is the figure to trust on a shared
 * machine; the aim (issue 8) is N = 20 at >= 200x real time.
 * Usage: bench_cable [SCENE] [REPEATS] [N...]  (default scenes/paper/turning_B.yaml, 3,
 * and N = 0 10 20 40, where 0 is the spring; one N alone suits callgrind) */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scene.h"

static double clock_s(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int bench(const char *path, int segments, int repeats)
{
    char model[64], seg[64];
    snprintf(model, sizeof model, "vehicle.umbilical.model=%s", segments ? "lumped" : "spring");
    snprintf(seg, sizeof seg, "vehicle.umbilical.segments=%d", segments ? segments : 1);
    const char *sets[] = {model, seg};
    gs_scene sc;
    gs_error err;
    if (gs_scene_load(&sc, path, sets, segments ? 2 : 1, &err)) {
        char msg[1024];
        gs_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "bench_cable: %s\n", msg);
        return 2;
    }
    double wall[32], cpu[32];
    for (int k = 0; k < repeats; k++) {
        gs_sim *sim = gs_sim_make(&sc.sim, &err);
        gs_record rec;
        gs_record_init(&rec);
        double w0 = clock_s(CLOCK_MONOTONIC), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
        if (!sim || gs_sim_run(sim, &rec, NULL, NULL, &err)) {
            fprintf(stderr, "bench_cable: run failed: %s\n", err.message);
            return 1;
        }
        wall[k] = clock_s(CLOCK_MONOTONIC) - w0;
        cpu[k] = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
        gs_record_free(&rec);
        gs_sim_free(sim);
    }
    qsort(wall, (size_t)repeats, sizeof(double), cmp);
    qsort(cpu, (size_t)repeats, sizeof(double), cmp);
    double w = wall[repeats / 2], c = cpu[repeats / 2], d = sc.sim.duration_s;
    printf("| %-7s | %2s | %8.3f | %8.3f | %8.0f | %8.0f |\n", segments ? "lumped" : "spring",
           segments ? seg + strlen("vehicle.umbilical.segments=") : "-", w, c, d / w, d / c);
    gs_scene_free(&sc);
    return 0;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "scenes/paper/turning_B.yaml";
    int repeats = argc > 2 ? atoi(argv[2]) : 3;
    if (repeats < 1 || repeats > 32) {
        fprintf(stderr, "bench_cable: REPEATS must be 1..32\n");
        return 2;
    }
    printf("bench_cable: %s, median of %d\n\n", path, repeats);
    printf("| model   |  N | wall (s) | CPU (s)  | RTF wall | RTF CPU  |\n");
    printf("|---------|----|----------|----------|----------|----------|\n");
    int segs[16] = {0, 10, 20, 40}, n_segs = 4;
    if (argc > 3) {
        n_segs = 0;
        for (int i = 3; i < argc && n_segs < 16; i++) {
            segs[n_segs] = atoi(argv[i]);
            if (segs[n_segs] < 0 || segs[n_segs] > 400) {
                fprintf(stderr, "bench_cable: N must be 0 (spring) or 1..400, got %s\n", argv[i]);
                return 2;
            }
            n_segs++;
        }
    }
    for (int i = 0; i < n_segs; i++)
        if (bench(path, segs[i], repeats)) return 1;
    return 0;
}
