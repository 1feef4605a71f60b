/* current: the depth-profiled current; see current.h. */
#include "current.h"

#include "detmath.h"

gs_current_desc gs_current_desc_resolve(const gs_current_desc *d)
{
    gs_current_desc r = *d;
    if (r.water_depth_m == 0.0) r.water_depth_m = 100.0;
    if (r.exponent == 0.0) r.exponent = 1.0 / 7.0;
    return r;
}

double gs_current_speed(const gs_current_desc *d, double z_m)
{
    double speed = d->speed_m_s;
    if (speed != 0.0 && d->profile == GS_CURRENT_POWER_LAW) {
        double h = d->water_depth_m - z_m; /* height above the seabed */
        if (h <= 0.0)
            speed = 0.0;
        else if (h < d->water_depth_m)
            speed *= gs_pow(h / d->water_depth_m, d->exponent);
    }
    return speed;
}

void gs_current_velocity(const gs_current_desc *d, double z_m, double *vn, double *ve)
{
    double speed = gs_current_speed(d, z_m);
    double s, c;
    gs_sincos(d->direction_rad, &s, &c);
    *vn = speed * c;
    *ve = speed * s;
}
