/* spectrum: the paper's JONSWAP form; see spectrum.h. Evaluated with the
 * deterministic exp/pow so that the component amplitudes, and so the sea,
 * are the same bits on every machine. */
#include "spectrum.h"

#include "detmath.h"

/* omega_p T1 = (4 * 944 / 5)^(1/4): where dS/domega = 0 for gamma = 1. */
double gs_jonswap_t1_s(double omega_peak_rad_s) { return gs_pow(4.0 * 944.0 / 5.0, 0.25) / omega_peak_rad_s; }

double gs_jonswap_density(double omega, double hs_m, double omega_peak, double gamma)
{
    if (omega <= 0.0 || hs_m <= 0.0) return 0.0;
    double t1 = gs_jonswap_t1_s(omega_peak);
    double t14 = t1 * t1 * t1 * t1;
    double w4 = omega * omega * omega * omega;
    double pm = 155.0 * hs_m * hs_m / (t14 * w4 * omega) * gs_exp(-944.0 / (t14 * w4));
    double sigma = omega <= 5.24 / t1 ? 0.07 : 0.09;
    double q = (0.191 * omega * t1 - 1.0) / (1.4142135623730951 * sigma);
    double y = gs_exp(-q * q);
    return pm * gs_pow(gamma, y);
}
