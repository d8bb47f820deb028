/* bfbGasParticleHeat.h -- the gas side of the gas-particle heat exchange, Eqs. (3), (5), (8).
 *
 * fix bfb/exchange integrates each particle's m c dT/dt = hA (T_g* - T_p) + q_other exactly
 * over one coupling interval at the gas temperature T_g* the particle was given, and
 * returns the heat Q_i (J) it received.  The gas cell then gets
 *
 *     S_c = B_c - A_c T_g     (W/m3),  A_c = sum_i hA_i / V_c,
 *                                       B_c = (sum_i hA_i T_g*_c - sum_i Q_i/dt) / V_c,
 *
 * which is -sum_i Q_i/(V_c dt) exactly at T_g = T_g* and is implicit in T_g.  Implicit
 * matters: in a packed cell the gas's own thermal response time eps rho c_p V/sum hA is
 * ~1e-6 s, far below the CFD step, so an explicit source would be unstable.  The gas then
 * receives the linearised S_c at its new temperature, not -sum Q_i/dt; the difference,
 * D_c = A_c (T_g,new - T_g*) V_c dt (J), is handed to the particles of the cell in
 * proportion to their hA (bfb_heat_distribute), so gas + particles conserve energy to
 * round-off (the caller passes as hA the exact response m c (1 - exp(-hA dt/(m c)))/dt of
 * each particle over the step, so that no particle is handed more than takes it to the
 * gas temperature).  The particles' heat capacity exceeds the gas's by ~1e3 in a bed, so this
 * correction is a tiny, unconditionally stable change of their temperature (handing it to
 * the gas instead, as a carried source, would oscillate for the same reason as explained
 * for momentum in bfbExchange.h).
 *
 * Radiation environment (Table 1): T_env = eps_O T_g,O + (1 - eps_O) T_p,O over a sub-domain
 * O, here the particle's cell and its face neighbours (bfb_environment_temperature).
 */
#ifndef BFB_GAS_PARTICLE_HEAT_H
#define BFB_GAS_PARTICLE_HEAT_H

#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Per-cell A_c (W m^-3 K^-1) and B_c (W m^-3) from each particle's cell weights (CSR,
 * bfbVoidage.h: particle i's entries offsets[i] .. offsets[i+1]-1 of cells[]/weights[],
 * summing to 1; none: not this rank's, skipped), hA (W/K) and received heat Q (J) over
 * dt (s); T_ref: the gas temperature per cell the particles were given (K):
 *   A_c = sum_i w_ic hA_i/V_c,  B_c = sum_i w_ic (hA_i T_ref,c - Q_i/dt)/V_c.
 * Zeroes A and B first.  Q_total (may be NULL): sum of Q over the particles counted, J. */
int bfb_heat_exchange_assemble_weighted(size_t n_p, const size_t *offsets,
                                        const bfb_label *cells, const double *weights,
                                        const double *hA, const double *Q, double dt,
                                        size_t n_cells, const double *V_c,
                                        const double *T_ref, double *A, double *B,
                                        double *Q_total);

/* Distributes a per-cell heat D_c (J) to the particles in proportion to their weighted
 * hA there: D_i = sum_c D_c w_ic hA_i / sum_j w_jc hA_j.  Particles in no cell get 0.
 * work: n_cells doubles. */
int bfb_heat_distribute_weighted(size_t n_p, const size_t *offsets, const bfb_label *cells,
                                 const double *weights, const double *hA, size_t n_cells,
                                 const double *D_c, double *work, double *D_p);

/* Radiation environment temperature per cell (K), Table 1, over O = the cell and its
 * neighbours (CSR: neighbours of cell c are nbr[nbr_offsets[c] .. nbr_offsets[c+1]-1]):
 *   eps_O = sum eps V / sum V,  T_g,O = sum eps V T_g / sum eps V,
 *   T_p,O = mean temperature of the particles in O (number mean);
 *   T_env = eps_O T_g,O + (1 - eps_O) T_p,O, or T_g,O when O holds no particle.
 * T_p and cell per particle (cell -1 skipped).  work: 2 n_cells doubles. */
int bfb_environment_temperature(size_t n_cells, const bfb_label *nbr_offsets,
                                const bfb_label *nbr, const double *V_c, const double *eps,
                                const double *T_g, size_t n_p, const bfb_label *cell,
                                const double *T_p, double *work, double *T_env);

#ifdef __cplusplus
}
#endif
#endif /* BFB_GAS_PARTICLE_HEAT_H */
