/* bfbExchange.h -- conservative, implicit gas-particle momentum exchange.
 *
 * Setting (issue 4, "Langevin-style exchange").  Per CFD step dt the coupling
 * sends each particle i its drag coefficient K_i = beta V_p/(1-eps_g) (kg/s)
 * and the gas velocity at the particle u*_i; LIGGGHTS integrates the drag
 * K_i (u*_i - v_i(t)) over its sub-steps and returns the impulse the particle
 * actually received,
 *     J_i = int_dt K_i (u*_i - v_i(t)) dt = K_i dt (u*_i - vbar_i)      (kg m/s)
 * which defines vbar_i, the sub-step mean particle velocity.  J_i is the drag
 * impulse only: the -grad(p) V_p force of Eq. (9) is balanced by the gas's
 * -eps_g grad(p) ("model A") and is not part of the exchange.
 *
 * Conservation demands that the gas receive -sum_i J_i.  Per cell c, with
 * w_ic the share of particle i in cell c (1 for the centre cell, or the
 * divided-voidage fractions; sum_c w_ic = 1):
 *     A_c = (1/V_c) sum_i w_ic K_i                      (kg m^-3 s^-1)
 *     X_c = sum_i w_ic J_i                              (kg m/s)
 *     S_c(u) = -A_c u + B_c,  B_c = A_c u_c^ref - X_c / (V_c dt)  (N m^-3)
 * u_c^ref is the cell gas velocity when the step started (the field the u*_i
 * were taken from).  Then exactly (to round-off)
 *     S_c(u_c^ref) = -X_c/(V_c dt),   sum_c V_c dt S_c(u^ref) = -sum_i J_i,
 * and, if u*_i is the cell value u_c^ref,
 *     S_c(u) = -(1/V_c) sum_i w_ic K_i (u - vbar_i),
 * the implicit Langevin source of issue 4.  In OpenFOAM:
 *     UEqn == ... - fvm::Sp(Sp, U) + Su      with Sp = A_c, Su = B_c.
 * With the implicit part the gas is stable for any K dt / (eps rho V_c)
 * (stiff small particles); the explicit-only form is Sp = 0, Su = B_c - A_c u^ref.
 *
 * Solved with u = u^new the gas receives -X_c plus the linearisation
 * mismatch M_c = -A_c (u_c^new - u_c^ref) V_c dt.  bfb_exchange_mismatch
 * computes M_c; feeding it back with bfb_exchange_apply_carry into the next
 * step's Su (B_c -= M_c/(V_c dt)) makes the running total of momentum given
 * to the gas equal minus the running total of particle impulses, to
 * round-off, up to the one pending carry of the last step.
 */
#ifndef BFB_EXCHANGE_H
#define BFB_EXCHANGE_H

#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double J_total[3];    /* sum_i J_i over particles that were assembled, kg m/s */
    double J_lost[3];     /* impulse of particles in no local cell (not assembled) */
    size_t n_particles_lost;
} bfb_exchange_stats;

/* One cell per particle (cell[i] = -1: lost).
 *   K [n_p] kg/s (>= 0), J [3 n_p] kg m/s, dt > 0 s,
 *   V_c [n_cells] m^3, u_ref [3 n_cells] m/s.
 * Outputs Sp [n_cells] (A_c) and Su [3 n_cells] (B_c).  stats may be NULL. */
int bfb_exchange_assemble(size_t n_p, const bfb_label *cell, const double *K,
                          const double *J, double dt, size_t n_cells, const double *V_c,
                          const double *u_ref, double *Sp, double *Su,
                          bfb_exchange_stats *stats);

/* Weighted (divided) form: particle i's entries are offsets[i]..offsets[i+1]-1
 * of cells[]/weights[], the weights of one particle summing to 1 (as
 * bfb_sphere_*_fractions return).  A particle with no entries is lost. */
int bfb_exchange_assemble_weighted(size_t n_p, const size_t *offsets,
                                   const bfb_label *cells, const double *weights,
                                   const double *K, const double *J, double dt,
                                   size_t n_cells, const double *V_c, const double *u_ref,
                                   double *Sp, double *Su, bfb_exchange_stats *stats);

/* S_c = -Sp_c u_c + Su_c, N m^-3 (S [3 n_cells]). */
void bfb_exchange_source(size_t n_cells, const double *Sp, const double *Su,
                         const double *u, double *S);

/* Momentum given to the gas over dt by the source at velocity u:
 * P = sum_c V_c dt S_c(u), kg m/s. */
void bfb_exchange_gas_momentum(size_t n_cells, const double *V_c, double dt,
                               const double *Sp, const double *Su, const double *u,
                               double P[3]);

/* Linearisation mismatch after the gas solve, M_c = -Sp_c (u_new - u_ref) V_c dt
 * (M [3 n_cells], kg m/s); M_total (may be NULL) is its sum. */
int bfb_exchange_mismatch(size_t n_cells, const double *V_c, double dt, const double *Sp,
                          const double *u_new, const double *u_ref, double *M,
                          double M_total[3]);

/* Feed a mismatch back into the next step's explicit part: Su_c -= M_c/(V_c dt). */
int bfb_exchange_apply_carry(size_t n_cells, const double *V_c, double dt,
                             const double *M, double *Su);

/* vbar_i = u*_i - J_i / (K_i dt) (m/s), the sub-step mean particle velocity for
 * diagnostics; particles with K_i = 0 get vbar_i = u*_i. */
int bfb_exchange_mean_particle_velocity(size_t n_p, const double *K, const double *J,
                                        const double *u_at_particle, double dt,
                                        double *vbar);

/* The solids' share of the pressure force per cell (F [3 n_cells], N), assembled from
 * face values, also lands in cells that hold no particles: a face between a bed cell
 * and a particle-free cell (the bed's top, a floor above the inlet) gives half of its
 * (1 - eps)_f grad(p) to the empty side, where no particle would receive it (a
 * fluidized bed's pressure drop then falls short of its weight by about half a cell
 * over the bed height).  This moves the force of every cell with V_solid = 0 to its
 * neighbours (CSR: nbr[nbr_offsets[c] .. nbr_offsets[c+1]-1]) that hold solids, in
 * proportion to their solid volume (m3), so that the sum over the cells is kept.  A
 * particle-free cell without such neighbours keeps its force.  moved, stranded (may be
 * NULL): the total force moved and the total left in particle-free cells, N [3]. */
int bfb_solids_force_to_particle_cells(size_t n_cells, const bfb_label *nbr_offsets,
                                       const bfb_label *nbr, const double *V_solid,
                                       double *F, double moved[3], double stranded[3]);

#ifdef __cplusplus
}
#endif
#endif /* BFB_EXCHANGE_H */
