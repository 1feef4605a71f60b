/* test_plot_fixture: synthetic run folders for the plot tests, with shapes
 * whose extents are known in closed form (a circle of given radius, a
 * heading that settles on a target). */
#ifndef GS_TEST_PLOT_FIXTURE_H
#define GS_TEST_PLOT_FIXTURE_H

#include <stddef.h>

typedef struct fixture_desc {
    double radius_m;     /* SG circle radius; 0 -> 20 */
    double period_s;     /* one turn; 0 -> 100 */
    double duration_s;   /* 0 -> 100 */
    double dt_s;         /* 0 -> 0.1 */
    int heading_control; /* 1: heading settles on target_deg, no circle */
    double target_deg;
    double sg_mae_deg, sf_mae_deg; /* written to summary.json when heading_control */
    int extra_column;              /* 1: append an unknown column (must be ignored) */
} fixture_desc;

/* Writes dir/timeseries.csv and dir/summary.json (dir is created). Returns
 * the number of rows, or 0 on failure. */
size_t fixture_write(const char *dir, const fixture_desc *d);
/* mkdtemp under /tmp; returns a static-lifetime copy owned by the caller. */
char *fixture_tmpdir(void);
/* Reads a whole file (NUL-terminated); *len may be NULL. */
char *fixture_read(const char *path, size_t *len);
void fixture_rm_rf(const char *dir);

#endif
