/* output_csv: see output_csv.h. Numbers are printed with %.9g (enough for
 * every quantity's physical resolution, and bit-stable across runs), through
 * gs_format_g9, which gives the same text faster; NaN is written as "nan"
 * whatever its sign bit, so identical runs stay identical. */
#include "output_csv.h"

#include <math.h>

#include "../sim/constants.h"
#include "format_g9.h"

const char GS_CSV_HEADER[] = "t_s,sf_north_m,sf_east_m,sf_down_m,sf_heading_deg,sf_u_m_s,sf_v_m_s,sf_w_m_s,sf_r_deg_s,"
                             "sg_north_m,sg_east_m,sg_down_m,sg_heading_deg,sg_u_m_s,sg_v_m_s,sg_w_m_s,sg_r_deg_s,"
                             "rudder_deg,foil_pitch_deg,tension_n,wave_elevation_sf_m,"
                             "foil_aoa_deg,foil_thrust_n,wave_elevation_ref_m,heading_target_deg";

static void put(FILE *f, double v, int last)
{
    char buf[GS_G9_BUF + 1];
    int n = isnan(v) ? snprintf(buf, sizeof buf, "nan") : gs_format_g9(buf, v);
    buf[n] = last ? '\n' : ',';
    fwrite(buf, 1, (size_t)n + 1, f);
}

static void put_body(FILE *f, const gs_body_state *b)
{
    put(f, b->north_m, 0);
    put(f, b->east_m, 0);
    put(f, b->down_m, 0);
    put(f, b->heading_rad / GS_DEG, 0);
    put(f, b->u_m_s, 0);
    put(f, b->v_m_s, 0);
    put(f, b->w_m_s, 0);
    put(f, b->r_rad_s / GS_DEG, 0);
}

int gs_output_csv_write(FILE *f, const gs_record *rec)
{
    fputs(GS_CSV_HEADER, f);
    fputc('\n', f);
    for (size_t i = 0; i < rec->n; i++) {
        const gs_sample *s = &rec->samples[i];
        put(f, s->t_s, 0);
        put_body(f, &s->sf);
        put_body(f, &s->sg);
        put(f, s->rudder_rad / GS_DEG, 0);
        put(f, s->foil_pitch_rad / GS_DEG, 0);
        put(f, s->tension_n, 0);
        put(f, s->wave_elevation_sf_m, 0);
        put(f, s->foil_aoa_rad / GS_DEG, 0);
        put(f, s->foil_thrust_n, 0);
        put(f, s->wave_elevation_ref_m, 0);
        put(f, s->heading_target_rad / GS_DEG, 1);
    }
    return ferror(f) ? -1 : 0;
}
