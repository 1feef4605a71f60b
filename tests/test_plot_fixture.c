/* test_plot_fixture: writes synthetic glidesim run folders; see the header. */
#define _POSIX_C_SOURCE 200809L
#include "test_plot_fixture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define PI 3.14159265358979323846

static const char *HEADER = "t_s,sf_north_m,sf_east_m,sf_down_m,sf_heading_deg,sf_u_m_s,sf_v_m_s,sf_w_m_s,sf_r_deg_s,"
                            "sg_north_m,sg_east_m,sg_down_m,sg_heading_deg,sg_u_m_s,sg_v_m_s,sg_w_m_s,sg_r_deg_s,"
                            "rudder_deg,foil_pitch_deg,tension_n,wave_elevation_sf_m,"
                            "foil_aoa_deg,foil_thrust_n,wave_elevation_ref_m,heading_target_deg";

size_t fixture_write(const char *dir, const fixture_desc *in)
{
    fixture_desc d = *in;
    if (d.radius_m <= 0) d.radius_m = 20;
    if (d.period_s <= 0) d.period_s = 100;
    if (d.duration_s <= 0) d.duration_s = 100;
    if (d.dt_s <= 0) d.dt_s = 0.1;
    mkdir(dir, 0777);
    char path[1024];
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    FILE *f = fopen(path, "w");
    if (!f) return 0;
    fprintf(f, "%s%s\n", HEADER, d.extra_column ? ",mystery_column" : "");
    size_t rows = (size_t)lround(d.duration_s / d.dt_s) + 1;
    for (size_t i = 0; i < rows; i++) {
        double t = (double)i * d.dt_s, w = 2 * PI / d.period_s, th = w * t;
        double sgn, sge, sgh, sfh, tgt;
        if (d.heading_control) {
            sgh = d.target_deg * (1 - exp(-t / 15.0)) + 1.5 * sin(0.3 * t);
            sfh = sgh + 2.0 * sin(0.25 * t);
            sgn = 0.15 * t;
            sge = 0.02 * t;
            tgt = d.target_deg;
        } else {
            /* clockwise seen from above with north up, east right */
            sgn = d.radius_m * sin(th);
            sge = d.radius_m * (1 - cos(th));
            sgh = fmod(th * 180 / PI, 360.0);
            sfh = fmod(th * 180 / PI + 3.0 * sin(t), 360.0);
            if (sfh < 0) sfh += 360;
            tgt = NAN;
        }
        double sfn = sgn + 0.8, sfe = sge + 0.1;
        double sfd = -0.25 * sin(1.0 * t), sgd = 6.5 + 0.2 * sin(1.0 * t - 0.3);
        double su = 0.25 + 0.1 * sin(t), sv = -0.05 + 0.02 * sin(t);
        fprintf(f,
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,",
                t, sfn, sfe, sfd, sfh, su * 1.1, sv * 1.2, 0.25 * cos(t), 3.6 + sin(t), sgn, sge, sgd, sgh, su, sv,
                0.2 * cos(t), 3.6, d.heading_control ? 10 * sin(0.1 * t) : 20.0, 5 * sin(t), 150 + 40 * sin(t), -sfd,
                8 * sin(t), 12 + 4 * sin(t), -sfd);
        if (isnan(tgt))
            fprintf(f, "nan");
        else
            fprintf(f, "%.9g", tgt);
        fprintf(f, "%s\n", d.extra_column ? ",42" : "");
    }
    fclose(f);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    f = fopen(path, "w");
    if (!f) return 0;
    fprintf(f, "{\n  \"program\": \"glidesim\",\n  \"version\": \"test\",\n  \"seed\": 1,\n"
               "  \"scene\": {\"name\": \"fixture\", \"sea\": {\"hs_m\": 0.5}},\n"
               "  \"hs_target_m\": 0.5,\n  \"hs_realised_m\": 0.49,\n  \"phases\": [],\n");
    if (d.heading_control)
        fprintf(f,
                "  \"heading\": {\"target_deg\": %.9g, \"sf_mae_deg\": %.9g, \"sg_mae_deg\": %.9g, "
                "\"rudder_mv_deg\": 0.5},\n",
                d.target_deg, d.sf_mae_deg, d.sg_mae_deg);
    else
        fprintf(f, "  \"heading\": null,\n");
    fprintf(f, "  \"umbilical\": {\"tension_mean_n\": 150, \"tension_max_n\": 190, \"slack_fraction\": 0},\n"
               "  \"sg_speed_mean_m_s\": 0.25,\n  \"sf_speed_mean_m_s\": 0.275\n}\n");
    fclose(f);
    return rows;
}

char *fixture_tmpdir(void)
{
    char tmpl[] = "/tmp/gs_plot_test_XXXXXX";
    char *dir = mkdtemp(tmpl);
    if (!dir) return NULL;
    char *copy = malloc(strlen(dir) + 1);
    if (copy) strcpy(copy, dir);
    return copy;
}

char *fixture_read(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    buf[n] = '\0';
    if (len) *len = (size_t)n;
    return buf;
}

void fixture_rm_rf(const char *dir)
{
    char cmd[1200];
    if (strncmp(dir, "/tmp/gs_plot_test_", 18) != 0) return; /* never anything else */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
}
