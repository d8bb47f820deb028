/* Langevin-style gas-particle exchange as linear relaxations, integrated exactly over a
 * DEM step so that it is stable for any relaxation time, however small against dt.
 *
 * Momentum, Eq. (6) with the drag of Eq. (9):  m dv/dt = K (u - v) + F,
 *   K = beta V_p/(1 - eps_g) (kg/s), u the gas velocity, F every other force.
 * Heat, Eq. (8) with Table 1's convection:      m c dT/dt = hA (T_g - T) + q,
 *   hA (W/K), q every other heat flow (W).
 *
 * With z = K dt/m and E = exp(-z), the exact solution for F constant over the step is
 *   v(dt) = E v0 + (1 - E) u + (dt/m) phi(z) F
 *   x(dt) = x0 + dt phi(z) v0 + dt (1 - phi(z)) u + (dt^2/m) psi(z) F
 * with phi(z) = (1 - e^-z)/z and psi(z) = (z - 1 + e^-z)/z^2 (bfbPhi.h, the one
 * definition of both); as K -> 0 they tend to 1 and 1/2 and the step becomes velocity
 * Verlet.
 * In the DEM step F is the mean of the forces at the two ends (second order, exact
 * for constant F, e.g. gravity and a constant pressure-gradient force).
 *
 * The optional Ornstein-Uhlenbeck forcing (Uhlenbeck & Ornstein 1930; exact update of
 * Gillespie 1996, Phys. Rev. E 54, 2084) models unresolved gas velocity fluctuations of
 * variance sigma^2 per component: dv = (u - v)/tau dt + sqrt(2 sigma^2/tau) dW with
 * tau = m/K.  Its exact step adds sqrt(sigma^2 (1 - E^2)) xi, xi ~ N(0,1), so the
 * stationary velocity variance about u is sigma^2 (fluctuation-dissipation).
 *
 * SI units throughout: m kg, K kg/s, u v m/s, F N, x m, dt s, T K, hA W/K, q W. */
#ifndef BFB_RELAXATION_H
#define BFB_RELAXATION_H

#ifdef __cplusplus
#define restrict __restrict__
extern "C" {
#endif

/* E = exp(-z), phi(z), psi(z) for z = K dt/m >= 0. */
void bfb_relaxation_factors(double z, double *decay, double *phi, double *psi);

/* The coefficients of one particle's exact step, for its K, m and dt.  They change
 * only when the coupling hands over a new K, so a DEM code computes them once per
 * coupling interval (exp and expm1 are most of the cost) and each step is then a few
 * fused multiply-adds:
 *   x   = x0 + c[0] v0 + c[1] u + c[2] f0          (drift)
 *   v_h = c[3] v0 + c[4] u + c[5] f0                (mid-step velocity)
 *   v1  = c[6] v0 + c[7] u + c[8] (f0 + f1) + noise (kick)
 *   c[9] = dt/(2 m), to recover v0 from velocity Verlet's half step. */
enum { BFB_EXCHANGE_NCOEF = 10 };
void bfb_exchange_coefficients(double dt, double mass, double drag_coefficient,
                               double coef[BFB_EXCHANGE_NCOEF]);

/* The same step kept in 6 numbers, for a DEM code that caches it per atom (memory
 * traffic, not arithmetic, bounds its passes over 1e5 atoms): phi(z), (dt^2/m) psi(z),
 * exp(-z/2), (dt/2m) phi(z/2), exp(-z), dt/(2m).  bfb_exchange_coefficients_from_factors
 * rebuilds the 10 coefficients from them by multiplications, to the bit. */
enum {
    BFB_EXCHANGE_PHI, BFB_EXCHANGE_C2, BFB_EXCHANGE_E_HALF, BFB_EXCHANGE_C5, BFB_EXCHANGE_E,
    BFB_EXCHANGE_HALF_DT_OVER_M, BFB_EXCHANGE_NFACTOR
};
void bfb_exchange_factors(double dt, double mass, double drag_coefficient,
                          double factors[BFB_EXCHANGE_NFACTOR]);
static inline void bfb_exchange_coefficients_from_factors(double dt, const double *restrict f,
                                                          double *restrict coef)
{
    coef[0] = dt * f[BFB_EXCHANGE_PHI];
    coef[1] = dt * (1.0 - f[BFB_EXCHANGE_PHI]);
    coef[2] = f[BFB_EXCHANGE_C2];
    coef[3] = f[BFB_EXCHANGE_E_HALF];
    coef[4] = 1.0 - f[BFB_EXCHANGE_E_HALF];
    coef[5] = f[BFB_EXCHANGE_C5];
    coef[6] = f[BFB_EXCHANGE_E];
    coef[7] = 1.0 - f[BFB_EXCHANGE_E];
    coef[8] = f[BFB_EXCHANGE_HALF_DT_OVER_M] * f[BFB_EXCHANGE_PHI]; /* times (f0 + f1) */
    coef[9] = f[BFB_EXCHANGE_HALF_DT_OVER_M];
}
/* Inline: a DEM code calls them for every atom at every step. */
static inline void bfb_exchange_drift_coef(const double *restrict coef,
                                           const double gas_velocity[3],
                                           const double v_start[3], const double f_start[3],
                                           double *restrict x, double *restrict v_mid)
{
    for (int k = 0; k < 3; ++k) {
        x[k] += coef[0] * v_start[k] + coef[1] * gas_velocity[k] + coef[2] * f_start[k];
        v_mid[k] = coef[3] * v_start[k] + coef[4] * gas_velocity[k] + coef[5] * f_start[k];
    }
}

static inline void bfb_exchange_kick_coef(const double *restrict coef, double dt, double mass,
                                          const double gas_velocity[3], const double v_start[3],
                                          const double f_start[3], const double f_end[3],
                                          const double noise[3], double *restrict v_end,
                                          double *restrict impulse)
{
    for (int k = 0; k < 3; ++k) {
        const double f_sum = f_start[k] + f_end[k];
        v_end[k] = coef[6] * v_start[k] + coef[7] * gas_velocity[k] + coef[8] * f_sum + noise[k];
        impulse[k] = mass * (v_end[k] - v_start[k]) - 0.5 * dt * f_sum;
    }
}


/* Position over the step and the mid-step velocity (used by contact damping while the
 * forces at the end of the step are computed).  f_start: forces at the step start. */
void bfb_exchange_drift(double dt, double mass, double drag_coefficient,
                        const double gas_velocity[3], const double v_start[3],
                        const double f_start[3], double x[3], double v_mid[3]);

/* Velocity at the end of the step and the impulse the exchange gave the particle,
 * m (v_end - v_start) - dt (f_start + f_end)/2, which the gas takes back.
 * noise[3]: standard normal numbers times the OU amplitude (zeros for none). */
void bfb_exchange_kick(double dt, double mass, double drag_coefficient,
                       const double gas_velocity[3], const double v_start[3],
                       const double f_start[3], const double f_end[3],
                       const double noise[3], double v_end[3], double impulse[3]);

/* sqrt(sigma^2 (1 - exp(-2 z))): the OU kick amplitude per component, m/s. */
double bfb_ou_amplitude(double velocity_variance, double z);

/* The heat flow (W) that, added to q_other and integrated explicitly over dt, gives the
 * exact exponential relaxation of T towards T_g + q_other/hA:
 *   q = (1 - E)/z' hA (T_g - T) + ((1 - E)/z' - 1) q_other,  z' = hA dt/(m c),
 * i.e. phi(z') times the instantaneous convection, corrected for q_other.  The heat the
 * gas gave the particle over the step is q dt.  heat_capacity = m c (J/K). */
double bfb_exchange_heat_flow(double dt, double heat_capacity, double hA,
                              double particle_temperature, double gas_temperature,
                              double other_heat_flow);

/* The same with phi(z') prepared (z' = hA dt/(m c)). */
double bfb_exchange_heat_flow_prepared(double phi, double hA, double particle_temperature,
                                       double gas_temperature, double other_heat_flow);

#ifdef __cplusplus
}
#undef restrict
#endif
#endif
