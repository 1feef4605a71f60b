/* bench_startup: what a glidesim process costs from exec to exit, per
 * command: wall time and peak resident memory (median of several runs, each a
 * fresh process: fork, exec, wait4), the CPU time it used (user + system,
 * less disturbed by other work on the machine than wall time), and the
 * number of shared libraries the
 * dynamic loader mapped (counted once per command from LD_DEBUG=files, so
 * libraries loaded late with dlopen count too). Memory and library counts do
 * not depend on how busy the machine is; wall times do.
 * For the 200 s run it also times the simulation alone in this process (load,
 * set up, integrate: what bench_sim measures), wall and CPU, once after each
 * process so that the two see the same load, and reports the median of the
 * pairs' ratios: what the process adds.
 * Usage: bench_startup [GLIDESIM] [REPEATS]  (default build/glidesim, 7);
 * run from the source folder (it reads scenes/ and tests/golden/). */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "scene.h"

#define MAX_REPEATS  64
#define SCENE_B      "scenes/paper/turning_B.yaml"
#define SCENE_LUMPED "scenes/umbilical/lumped_B.yaml"
#define RUN_200      "run, 200 s condition B"

typedef struct bench_case {
    const char *label;
    const char *argv[12]; /* after the program; NULL-terminated */
} bench_case;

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

/* Runs PROG ARGV once with stdout/stderr to /dev/null; LD_DEBUG_FILE set
 * makes the loader log the objects it maps there. Returns the exit status
 * (-1 on failure to run), the wall time and the peak RSS in KiB. */
static int run_once(const char *prog, const char *const *args, const char *ld_debug_file, double *wall_s, double *cpu_s,
                    long *maxrss_kib, pid_t *child)
{
    const char *argv[16];
    int n = 0;
    argv[n++] = prog;
    for (int i = 0; args[i] && n < 15; i++) argv[n++] = args[i];
    argv[n] = NULL;
    double t0 = now_s();
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (child) *child = pid;
    if (pid == 0) {
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) {
            dup2(devnull, 1);
            dup2(devnull, 2);
        }
        if (ld_debug_file) {
            setenv("LD_DEBUG", "files", 1);
            setenv("LD_DEBUG_OUTPUT", ld_debug_file, 1);
        }
        execv(prog, (char *const *)argv);
        _exit(127);
    }
    int status;
    struct rusage ru;
    if (wait4(pid, &status, 0, &ru) != pid) return -1;
    *wall_s = now_s() - t0;
    *maxrss_kib = ru.ru_maxrss;
    *cpu_s = (double)ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
             1e-6 * ru.ru_stime.tv_usec;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* The number of shared objects the loader mapped in one run (one "generating
 * link map" line each; the program itself, ld.so and the vDSO are not in it). */
static int count_libraries(const char *prog, const char *const *args)
{
    char base[64], path[96];
    snprintf(base, sizeof base, "/tmp/bench_startup_ld.%d", (int)getpid());
    double w, c;
    long m;
    pid_t pid;
    if (run_once(prog, args, base, &w, &c, &m, &pid) < 0) return -1;
    /* the loader appends the child's process id to the file name */
    snprintf(path, sizeof path, "%s.%d", base, (int)pid);
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    int count = 0;
    char line[1024];
    while (fgets(line, sizeof line, f))
        if (strstr(line, "generating link map")) count++;
    fclose(f);
    remove(path);
    return count;
}

/* The simulation alone, in this process: scene load + gs_sim_make + run. */
static double cpu_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* One run of the simulation alone, wall and CPU time; 0 or -1. */
static int sim_alone_once(const char *scene, double *wall_s, double *cpu_s)
{
    gs_scene sc;
    gs_error err;
    double t0 = now_s(), c0 = cpu_now_s();
    if (gs_scene_load(&sc, scene, NULL, 0, &err)) return -1;
    gs_sim *sim = gs_sim_make(&sc.sim, &err);
    gs_record rec;
    gs_record_init(&rec);
    int rc = !sim || gs_sim_run(sim, &rec, NULL, NULL, &err) ? -1 : 0;
    *wall_s = now_s() - t0;
    *cpu_s = cpu_now_s() - c0;
    gs_record_free(&rec);
    gs_sim_free(sim);
    gs_scene_free(&sc);
    return rc;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof(double), cmp);
    return v[n / 2];
}

int main(int argc, char **argv)
{
    const char *prog = argc > 1 ? argv[1] : "build/glidesim";
    int repeats = argc > 2 ? atoi(argv[2]) : 7;
    if (repeats < 1 || repeats > MAX_REPEATS) repeats = 7;
    if (access(prog, X_OK)) {
        fprintf(stderr, "bench_startup: %s is not an executable (usage: bench_startup [GLIDESIM] [REPEATS])\n", prog);
        return 2;
    }
    char out[64];
    snprintf(out, sizeof out, "/tmp/bench_startup_out.%d", (int)getpid());
    const bench_case cases[] = {
        {"--help", {"--help", NULL}},
        {"run, 1 s scene (spring: no umbilical.nc)",
         {"run", SCENE_B, "-q", "-o", out, "--set", "sim.duration_s=1", NULL}},
        {"run, 1 s scene, output.umbilical_nc=always",
         {"run", SCENE_B, "-q", "-o", out, "--set", "sim.duration_s=1", "--set", "output.umbilical_nc=always", NULL}},
        {"run, 1 s lumped cable (writes umbilical.nc)",
         {"run", SCENE_LUMPED, "-q", "-o", out, "--set", "sim.duration_s=1", NULL}},
        {RUN_200, {"run", SCENE_B, "-q", "-o", out, NULL}},
        {"hash, one PNG", {"hash", "tests/golden/follow_calm/frame-00.png", NULL}},
        {"render, 1 s (1280x720, 30 fps)",
         {"render", "scenes/demo.yaml", "-q", "-o", out, "--set", "sim.duration_s=1", NULL}},
    };
    printf("%s, median of %d runs (wall time depends on the machine's load; memory and libraries do not)\n\n", prog,
           repeats);
    printf("| command | wall (ms) | CPU (ms) | peak RSS (MiB) | shared libraries |\n|---|---|---|---|---|\n");
    double sim_wall[MAX_REPEATS], sim_cpu[MAX_REPEATS], ratio_wall[MAX_REPEATS], ratio_cpu[MAX_REPEATS];
    int have200 = 0;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        double wall[MAX_REPEATS], cpu[MAX_REPEATS], rss[MAX_REPEATS];
        int is200 = !strcmp(cases[c].label, RUN_200);
        for (int k = 0; k < repeats; k++) {
            long kib;
            int rc = run_once(prog, cases[c].argv, NULL, &wall[k], &cpu[k], &kib, NULL);
            if (rc != 0) {
                fprintf(stderr, "bench_startup: '%s' exited with %d\n", cases[c].label, rc);
                return 1;
            }
            rss[k] = kib / 1024.0;
            /* the simulation alone right after each process, so that both
             * see the same load; the ratio is taken per pair */
            if (is200) {
                if (sim_alone_once(SCENE_B, &sim_wall[k], &sim_cpu[k])) {
                    fprintf(stderr, "bench_startup: the simulation of %s failed\n", SCENE_B);
                    return 1;
                }
                ratio_wall[k] = wall[k] / sim_wall[k];
                ratio_cpu[k] = cpu[k] / sim_cpu[k];
            }
        }
        qsort(wall, (size_t)repeats, sizeof(double), cmp);
        qsort(cpu, (size_t)repeats, sizeof(double), cmp);
        qsort(rss, (size_t)repeats, sizeof(double), cmp);
        int libs = count_libraries(prog, cases[c].argv);
        printf("| `%s` | %.1f | %.1f | %.1f | %d |\n", cases[c].label, wall[repeats / 2] * 1e3, cpu[repeats / 2] * 1e3,
               rss[repeats / 2], libs);
        have200 |= is200;
    }
    if (have200)
        printf("\nsimulation alone (load + set up + run, in process, after each 200 s `run` process): %.1f ms wall, "
               "%.1f ms CPU; the process takes %+.1f %% wall, %+.1f %% CPU (medians of the pairs' ratios)\n",
               median(sim_wall, repeats) * 1e3, median(sim_cpu, repeats) * 1e3,
               100.0 * (median(ratio_wall, repeats) - 1.0), 100.0 * (median(ratio_cpu, repeats) - 1.0));
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", out);
    if (system(cmd)) return 1;
    return 0;
}
