/* cli_test_util: running $GLIDESIM as a subprocess in tests, capturing its
 * output, and small file helpers. */
#ifndef GS_CLI_TEST_UTIL_H
#define GS_CLI_TEST_UTIL_H

#include <stddef.h>
#include <sys/types.h>

typedef struct cli_result {
    int status;      /* exit status, or -1 if it did not exit normally */
    char *out, *err; /* captured stdout / stderr (malloc'd, NUL-terminated) */
} cli_result;

/* Runs $GLIDESIM with args (NULL-terminated), in the folder cwd (NULL: the
 * test's own). */
cli_result cli_run(const char *cwd, const char *const *args);
void cli_result_free(cli_result *r);

/* The timeseries.csv header, written out here and not taken from
 * app/output_csv.c: it is the interface the tests hold the program to. */
#define CLI_CSV_HEADER                                                                                                 \
    "t_s,sf_north_m,sf_east_m,sf_down_m,sf_heading_deg,sf_u_m_s,sf_v_m_s,sf_w_m_s,sf_r_deg_s,"                         \
    "sg_north_m,sg_east_m,sg_down_m,sg_heading_deg,sg_u_m_s,sg_v_m_s,sg_w_m_s,sg_r_deg_s,"                             \
    "rudder_deg,foil_pitch_deg,tension_n,wave_elevation_sf_m,"                                                         \
    "foil_aoa_deg,foil_thrust_n,wave_elevation_ref_m,heading_target_deg"

/* Fails the current cmocka test, showing stderr, unless the exit status is status. */
void cli_expect_status(const cli_result *r, int status);

/* A fresh empty folder <build>/cli_tests/<name> (removed first if present). */
const char *cli_fresh_dir(const char *name, char *buf, size_t size);
/* Whole file, or NULL; *len gets its length. */
char *cli_read_file(const char *path, size_t *len);
/* dir/name whole, failing the current test if it cannot be read. */
char *cli_read_in(const char *dir, const char *name, size_t *len);
int cli_path_exists(const char *path);
/* Entries in a folder (excluding . and .., and the run folder's lock file
 * .glidesim.lock), -1 if it cannot be read. */
int cli_dir_count(const char *path);
/* How many staging folders of the run folder dir (.NAME.glidesim-staging.PID
 * beside it) are left. */
int cli_staging_left(const char *dir);

/* Starts $GLIDESIM with args in the background (stdout discarded, stderr
 * to err_path) and returns its pid, for tests of concurrent runs and
 * signals. */
pid_t cli_spawn(const char *const *args, const char *err_path);
/* Waits for it: the exit status, 1000 + the signal if killed by one. */
int cli_wait(pid_t pid);
void cli_sleep(double seconds);
/* Polls (10 ms) until the file exists and contains needle; 0, or -1 after
 * timeout_s. */
int cli_wait_for_file(const char *path, const char *needle, double timeout_s);

#endif
