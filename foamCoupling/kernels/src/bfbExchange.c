/* bfbExchange.c -- implicit momentum-exchange bookkeeping (algebra in bfbExchange.h). */
#include "bfbExchange.h"

#include <math.h>
#include <string.h>

static int common_ok(size_t n_p, const double *K, const double *J, double dt, size_t n_cells,
                     const double *V_c, const double *u_ref, const double *Sp, const double *Su)
{
    if (!(dt > 0.0) || !isfinite(dt)) return 0;
    if (n_p > 0 && (!K || !J)) return 0;
    if (n_cells > 0 && (!V_c || !u_ref || !Sp || !Su)) return 0;
    for (size_t c = 0; c < n_cells; ++c)
        if (!(V_c[c] > 0.0) || !isfinite(V_c[c])) return 0;
    for (size_t i = 0; i < n_p; ++i)
        if (!(K[i] >= 0.0) || !isfinite(K[i])) return 0;
    return 1;
}

/* Turns the accumulated sums (Sp = sum w K, Su = sum w J) into A_c and B_c. */
static void finish(size_t n_cells, const double *V_c, double dt, const double *u_ref,
                   double *Sp, double *Su)
{
    for (size_t c = 0; c < n_cells; ++c) {
        double A = Sp[c] / V_c[c];
        double inv = 1.0 / (V_c[c] * dt);
        Sp[c] = A;
        for (int a = 0; a < 3; ++a) Su[3 * c + a] = A * u_ref[3 * c + a] - Su[3 * c + a] * inv;
    }
}

static void start(size_t n_cells, double *Sp, double *Su, bfb_exchange_stats *st)
{
    for (size_t c = 0; c < n_cells; ++c) {
        Sp[c] = 0.0;
        Su[3 * c] = Su[3 * c + 1] = Su[3 * c + 2] = 0.0;
    }
    memset(st, 0, sizeof *st);
}

int bfb_exchange_assemble(size_t n_p, const bfb_label *cell, const double *K, const double *J,
                          double dt, size_t n_cells, const double *V_c, const double *u_ref,
                          double *Sp, double *Su, bfb_exchange_stats *stats)
{
    if (!common_ok(n_p, K, J, dt, n_cells, V_c, u_ref, Sp, Su) || (n_p > 0 && !cell))
        return BFB_EINVAL;
    bfb_exchange_stats st;
    start(n_cells, Sp, Su, &st);
    for (size_t i = 0; i < n_p; ++i) {
        const double *Ji = J + 3 * i;
        bfb_label c = cell[i];
        if (c < 0 || (size_t)c >= n_cells) {
            st.n_particles_lost++;
            for (int a = 0; a < 3; ++a) st.J_lost[a] += Ji[a];
            continue;
        }
        Sp[c] += K[i];
        for (int a = 0; a < 3; ++a) {
            Su[3 * (size_t)c + a] += Ji[a];
            st.J_total[a] += Ji[a];
        }
    }
    finish(n_cells, V_c, dt, u_ref, Sp, Su);
    if (stats) *stats = st;
    return BFB_OK;
}

int bfb_exchange_assemble_weighted(size_t n_p, const size_t *offsets, const bfb_label *cells,
                                   const double *weights, const double *K, const double *J,
                                   double dt, size_t n_cells, const double *V_c,
                                   const double *u_ref, double *Sp, double *Su,
                                   bfb_exchange_stats *stats)
{
    if (!common_ok(n_p, K, J, dt, n_cells, V_c, u_ref, Sp, Su) ||
        (n_p > 0 && (!offsets || (offsets[n_p] > 0 && (!cells || !weights)))))
        return BFB_EINVAL;
    for (size_t i = 0; i < n_p; ++i) {
        if (offsets[i + 1] < offsets[i]) return BFB_EINVAL;
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q)
            if (cells[q] < 0 || (size_t)cells[q] >= n_cells || !(weights[q] >= 0.0) ||
                !isfinite(weights[q]))
                return BFB_EINVAL;
    }
    bfb_exchange_stats st;
    start(n_cells, Sp, Su, &st);
    for (size_t i = 0; i < n_p; ++i) {
        const double *Ji = J + 3 * i;
        if (offsets[i + 1] == offsets[i]) {
            st.n_particles_lost++;
            for (int a = 0; a < 3; ++a) st.J_lost[a] += Ji[a];
            continue;
        }
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q) {
            size_t c = (size_t)cells[q];
            double w = weights[q];
            Sp[c] += w * K[i];
            for (int a = 0; a < 3; ++a) Su[3 * c + a] += w * Ji[a];
        }
        for (int a = 0; a < 3; ++a) st.J_total[a] += Ji[a];
    }
    finish(n_cells, V_c, dt, u_ref, Sp, Su);
    if (stats) *stats = st;
    return BFB_OK;
}

void bfb_exchange_source(size_t n_cells, const double *Sp, const double *Su, const double *u,
                         double *S)
{
    for (size_t c = 0; c < n_cells; ++c)
        for (int a = 0; a < 3; ++a) S[3 * c + a] = -Sp[c] * u[3 * c + a] + Su[3 * c + a];
}

void bfb_exchange_gas_momentum(size_t n_cells, const double *V_c, double dt, const double *Sp,
                               const double *Su, const double *u, double P[3])
{
    P[0] = P[1] = P[2] = 0.0;
    for (size_t c = 0; c < n_cells; ++c)
        for (int a = 0; a < 3; ++a)
            P[a] += (-Sp[c] * u[3 * c + a] + Su[3 * c + a]) * (V_c[c] * dt);
}

int bfb_exchange_mismatch(size_t n_cells, const double *V_c, double dt, const double *Sp,
                          const double *u_new, const double *u_ref, double *M,
                          double M_total[3])
{
    if (!(dt > 0.0) || (n_cells > 0 && (!V_c || !Sp || !u_new || !u_ref || !M)))
        return BFB_EINVAL;
    double T[3] = {0.0, 0.0, 0.0};
    for (size_t c = 0; c < n_cells; ++c)
        for (int a = 0; a < 3; ++a) {
            /* Same association as the source evaluation, so that
             * S(u_new) V dt = -X + M holds to round-off. */
            double m = (-Sp[c] * u_new[3 * c + a] + Sp[c] * u_ref[3 * c + a]) * (V_c[c] * dt);
            M[3 * c + a] = m;
            T[a] += m;
        }
    if (M_total) {
        M_total[0] = T[0];
        M_total[1] = T[1];
        M_total[2] = T[2];
    }
    return BFB_OK;
}

int bfb_exchange_apply_carry(size_t n_cells, const double *V_c, double dt, const double *M,
                             double *Su)
{
    if (!(dt > 0.0) || (n_cells > 0 && (!V_c || !M || !Su))) return BFB_EINVAL;
    for (size_t c = 0; c < n_cells; ++c)
        for (int a = 0; a < 3; ++a) Su[3 * c + a] -= M[3 * c + a] / (V_c[c] * dt);
    return BFB_OK;
}

int bfb_exchange_mean_particle_velocity(size_t n_p, const double *K, const double *J,
                                        const double *u, double dt, double *vbar)
{
    if (!(dt > 0.0) || (n_p > 0 && (!K || !J || !u || !vbar))) return BFB_EINVAL;
    for (size_t i = 0; i < n_p; ++i)
        for (int a = 0; a < 3; ++a)
            vbar[3 * i + a] =
                K[i] > 0.0 ? u[3 * i + a] - J[3 * i + a] / (K[i] * dt) : u[3 * i + a];
    return BFB_OK;
}

int bfb_solids_force_to_particle_cells(size_t n_cells, const bfb_label *nbr_offsets,
                                       const bfb_label *nbr, const double *V_solid,
                                       double *F, double moved[3], double stranded[3])
{
    if (n_cells > 0 && (!nbr_offsets || !nbr || !V_solid || !F)) return BFB_EINVAL;
    double m[3] = {0, 0, 0}, s[3] = {0, 0, 0};
    for (size_t c = 0; c < n_cells; ++c) {
        if (V_solid[c] > 0.0) continue;
        double *Fc = F + 3 * c;
        if (Fc[0] == 0.0 && Fc[1] == 0.0 && Fc[2] == 0.0) continue;
        double Vs = 0.0;
        for (bfb_label k = nbr_offsets[c]; k < nbr_offsets[c + 1]; ++k) {
            const bfb_label n = nbr[k];
            if (n < 0 || (size_t)n >= n_cells) return BFB_EINVAL;
            if (V_solid[n] > 0.0) Vs += V_solid[n];
        }
        if (!(Vs > 0.0)) {
            for (int d = 0; d < 3; ++d) s[d] += Fc[d];
            continue;
        }
        /* Only cells with solids receive, and they never give: one pass suffices. */
        for (bfb_label k = nbr_offsets[c]; k < nbr_offsets[c + 1]; ++k) {
            const bfb_label n = nbr[k];
            if (!(V_solid[n] > 0.0)) continue;
            const double w = V_solid[n] / Vs;
            for (int d = 0; d < 3; ++d) F[3 * (size_t)n + d] += w * Fc[d];
        }
        for (int d = 0; d < 3; ++d) {
            m[d] += Fc[d];
            Fc[d] = 0.0;
        }
    }
    if (moved) memcpy(moved, m, sizeof m);
    if (stranded) memcpy(stranded, s, sizeof s);
    return BFB_OK;
}
