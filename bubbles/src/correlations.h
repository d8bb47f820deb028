/* Bubble-size correlations (SI units throughout).  The minimum fluidisation velocity
 * they take is the project's one Wen-Yu U_mf, bfb_umf_wenyu (bfbFluidization.h). */
#ifndef BFB_CORRELATIONS_H
#define BFB_CORRELATIONS_H

#include "bfbFluidization.h"

/* Horio & Nonaka (1987): dD/dz = (0.3/Dt)(D_bM - D - gamma_M sqrt(Dt D)),
 * gamma_M = 0.0256 sqrt(Dt/g)/U_mf, D_bM = 2.59 g^-0.2 [A (U-U_mf)]^0.4,
 * D_b0 = 3.77 (U-U_mf)^2/g. Integrated in closed form (see .c) and solved for D
 * at height z. A: bed cross-section (m^2), Dt: bed diameter (m). NaN if U <= U_mf. */
double bfb_horio_nonaka(double z, double U, double Umf, double A, double Dt, double g);
/* The law's parameters: the porous plate's initial size D_b0, the maximum size D_bM and
 * gamma_M (m, m, -); -1 (all NaN) if U <= U_mf or A, Dt, U_mf are not positive. */
int bfb_horio_nonaka_parameters(double U, double Umf, double A, double Dt, double g,
                                double *Db0, double *DbM, double *gammaM);
/* The same growth law integrated numerically (RK4), for verification. */
double bfb_horio_nonaka_ode(double z, double U, double Umf, double A, double Dt, double g, int steps);

/* Darton et al. (1977): D_b = 0.54 (U-U_mf)^0.4 (h + 4 sqrt(A0))^0.8 g^-0.2;
 * A0: distributor catchment area per orifice (m^2, 0 for a porous plate). */
double bfb_darton(double h, double U, double Umf, double A0, double g);

/* Davidson-Harrison single-bubble rise velocity 0.711 sqrt(g d_b). */
double bfb_rise_velocity(double db, double g);

#endif
