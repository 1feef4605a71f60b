/* memory_limit: see memory_limit.h. */
#define _POSIX_C_SOURCE 200809L
#include "memory_limit.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "../sim/run_memory.h"
#include "cli_common.h"
#include "scene.h"

static void lower(double *limit, double v, const char *what, char *why, size_t why_size)
{
    if (v > 0 && v < *limit) {
        *limit = v;
        snprintf(why, why_size, "%s", what);
    }
}

/* memory.max of this process's cgroup (v2), 0 if none or "max". */
static double cgroup_max(void)
{
    FILE *f = fopen("/proc/self/cgroup", "r");
    if (!f) return 0;
    char line[1024], path[1200] = "";
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, "0::", 3)) {
            line[strcspn(line, "\n")] = '\0';
            snprintf(path, sizeof path, "/sys/fs/cgroup%s/memory.max", line + 3);
        }
    fclose(f);
    if (!path[0]) return 0;
    f = fopen(path, "r");
    if (!f) return 0;
    char buf[64] = "";
    double v = 0;
    if (fgets(buf, sizeof buf, f) && strncmp(buf, "max", 3)) v = strtod(buf, NULL);
    fclose(f);
    return v;
}

double gs_memory_limit_bytes(char *why, size_t why_size)
{
    double limit = 1e300;
    snprintf(why, why_size, "no limit known");
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0)
        lower(&limit, (double)pages * (double)page, "the machine's physical memory", why, why_size);
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
        lower(&limit, (double)rl.rlim_cur, "the address-space limit (ulimit -v)", why, why_size);
    if (getrlimit(RLIMIT_DATA, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
        lower(&limit, (double)rl.rlim_cur, "the data-size limit (ulimit -d)", why, why_size);
    lower(&limit, cgroup_max(), "the cgroup's memory.max (a job or container limit)", why, why_size);
    const char *env = getenv("GLIDESIM_MEMORY_LIMIT_MB");
    if (env && *env) lower(&limit, strtod(env, NULL) * 1048576.0, "GLIDESIM_MEMORY_LIMIT_MB", why, why_size);
    return limit;
}

static void human(double bytes, char *buf, size_t size)
{
    if (bytes >= 1e9)
        snprintf(buf, size, "%.1f GB", bytes / 1e9);
    else
        snprintf(buf, size, "%.0f MB", bytes / 1e6);
}

int gs_memory_check_scene(const gs_scene *sc)
{
    double need = gs_run_memory_bytes(&sc->sim);
    char why[128];
    double limit = gs_memory_limit_bytes(why, sizeof why);
    /* Leave room for the program itself, the renderer and the OS. */
    double allowed = limit * 0.8;
    if (need <= allowed) return 0;
    char a[32], b[32];
    human(need, a, sizeof a);
    human(allowed, b, sizeof b);
    const gs_sim_desc *d = &sc->sim;
    gs_error err;
    memset(&err, 0, sizeof err);
    gs_error_set(&err, GS_ERR_INPUT, sc->path, 0, "sim.duration_s",
                 "the run would hold %s in memory (%.0f samples at sim.output_period_s = %g s and %.0f steps of "
                 "sim.dt_s = %g s), more than the %s allowed (80%% of %s); shorten the run or lengthen "
                 "sim.output_period_s",
                 a, d->duration_s / d->output_period_s + 1, d->output_period_s, d->duration_s / d->dt_s, d->dt_s, b,
                 why);
    gs_cli_print_error(&err);
    return 2;
}
