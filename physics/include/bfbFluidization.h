/* Particle Reynolds number, Archimedes number and minimum fluidisation velocity: one
 * definition each, for the coupling's drag and heat-transfer kernels, bfbBubbles and
 * the verification scripts (through ctypes).
 *
 * SI units, named in the arguments: lengths m, densities kg/m^3, viscosities Pa s,
 * velocities m/s, accelerations m/s^2.  Every function returns NaN on input outside its
 * domain (named with each function), never a number that looks valid. */
#ifndef BFB_FLUIDIZATION_H
#define BFB_FLUIDIZATION_H

#ifdef __cplusplus
extern "C" {
#endif

/* Re_p = eps_g rho_g d_p |u_g - v_p| / mu_g (dimensionless), the superficial-slip
 * Reynolds number that the drag laws and the Nusselt correlations are written in
 * (Eq. (9) and Table 1 of the model paper).  eps_g in [0, 1], rho_g, d_p, slip >= 0,
 * mu_g > 0, all finite. */
double bfb_particle_reynolds(double eps_g, double rho_g_kg_m3, double d_p_m, double slip_m_s,
                             double mu_g_Pa_s);

/* Ar = d^3 rho_g (rho_p - rho_g) g / mu^2 (dimensionless).  d, rho_g, mu, g > 0 and
 * rho_p > rho_g, all finite. */
double bfb_archimedes(double d_p_m, double rho_g_kg_m3, double rho_p_kg_m3, double mu_g_Pa_s,
                      double g_m_s2);

/* Wen & Yu (1966), AIChE J. 12, 610: minimum fluidisation velocity (m/s),
 *     Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7,   U_mf = Re_mf mu / (rho_g d),
 * evaluated as 0.0408 Ar / (sqrt(33.7^2 + 0.0408 Ar) + 33.7), without the cancellation
 * of the printed form at small Ar.  The domain of bfb_archimedes. */
double bfb_umf_wenyu(double d_p_m, double rho_g_kg_m3, double rho_p_kg_m3, double mu_g_Pa_s,
                     double g_m_s2);

#ifdef __cplusplus
}
#endif
#endif
