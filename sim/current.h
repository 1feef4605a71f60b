/* current: the ocean current, a horizontal flow toward a compass direction
 * whose speed falls with depth as v(z) = v_s (h/h_w)^(1/7), h the height above
 * the seabed (h = h_w - z), so the full speed is at the surface. */
#ifndef GS_CURRENT_H
#define GS_CURRENT_H

typedef enum gs_current_profile {
    GS_CURRENT_POWER_LAW = 0, /* the paper's 1/7 law */
    GS_CURRENT_UNIFORM
} gs_current_profile;

typedef struct gs_current_desc {
    double speed_m_s;     /* at the surface */
    double direction_rad; /* flows toward; 0 = north, pi/2 = east */
    gs_current_profile profile;
    double water_depth_m; /* h_w; 0 -> 100 */
    double exponent;      /* 0 -> 1/7 */
} gs_current_desc;

gs_current_desc gs_current_desc_resolve(const gs_current_desc *d);
/* Speed (m/s) of the current at depth z_m (>= 0). */
double gs_current_speed(const gs_current_desc *d, double z_m);
/* NED velocity (north, east) of the current at depth z_m (>= 0). */
void gs_current_velocity(const gs_current_desc *d, double z_m, double *vn_m_s, double *ve_m_s);

#endif
