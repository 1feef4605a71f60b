/* spectrum: the JONSWAP wave spectrum in the paper's form (Eq. 12, the ITTC
 * form in the mean period T1, after Fossen 2011):
 *   S(w) = 155 Hs^2 / (T1^4 w^5) exp(-944 / (T1^4 w^4)) gamma^Y,
 *   Y = exp(-((0.191 w T1 - 1) / (sqrt 2 sigma))^2), sigma 0.07 / 0.09,
 * with T1 = 0.8343 Tp (the peak sits at 5.2422 / T1). Already normalised:
 * 4 sqrt(m0) = Hs for gamma = 3.3 (physics notes (a)). */
#ifndef GS_SPECTRUM_H
#define GS_SPECTRUM_H

/* T1 from the peak frequency: T1 = 5.2422 / omega_p (exactly (3776/5)^(1/4)). */
double gs_jonswap_t1_s(double omega_peak_rad_s);
/* S(omega) in m^2 s. */
double gs_jonswap_density(double omega_rad_s, double hs_m, double omega_peak_rad_s, double gamma);

#endif
