#include "bfbGasParticleHeat.h"

#include <math.h>
#include <string.h>

int bfb_heat_exchange_assemble_weighted(size_t n_p, const size_t *offsets,
                                        const bfb_label *cells, const double *weights,
                                        const double *hA, const double *Q, double dt,
                                        size_t n_cells, const double *V_c,
                                        const double *T_ref, double *A, double *B,
                                        double *Q_total)
{
    if ((n_p && (!offsets || !hA || !Q || (offsets[n_p] && (!cells || !weights)))) || !V_c ||
        !T_ref || !A || !B || !(dt > 0))
        return BFB_EINVAL;
    memset(A, 0, n_cells * sizeof *A);
    memset(B, 0, n_cells * sizeof *B);
    double total = 0;
    for (size_t i = 0; i < n_p; ++i) {
        if (offsets[i + 1] == offsets[i]) continue;
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q) {
            const bfb_label c = cells[q];
            if (c < 0 || (size_t)c >= n_cells) return BFB_EINVAL;
            A[c] += weights[q] * hA[i];
            B[c] += weights[q] * (hA[i] * T_ref[c] - Q[i] / dt);
        }
        total += Q[i];
    }
    for (size_t c = 0; c < n_cells; ++c) {
        A[c] /= V_c[c];
        B[c] /= V_c[c];
    }
    if (Q_total) *Q_total = total;
    return BFB_OK;
}

int bfb_heat_distribute_weighted(size_t n_p, const size_t *offsets, const bfb_label *cells,
                                 const double *weights, const double *hA, size_t n_cells,
                                 const double *D_c, double *work, double *D_p)
{
    if ((n_p && (!offsets || !hA || !D_p || (offsets[n_p] && (!cells || !weights)))) || !D_c ||
        !work)
        return BFB_EINVAL;
    memset(work, 0, n_cells * sizeof *work);
    for (size_t i = 0; i < n_p; ++i)
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q) {
            const bfb_label c = cells[q];
            if (c < 0 || (size_t)c >= n_cells) return BFB_EINVAL;
            work[c] += weights[q] * hA[i];
        }
    for (size_t i = 0; i < n_p; ++i) {
        double d = 0.0;
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q) {
            const bfb_label c = cells[q];
            if (work[c] > 0) d += D_c[c] * weights[q] * hA[i] / work[c];
        }
        D_p[i] = d;
    }
    return BFB_OK;
}

int bfb_environment_temperature(size_t n_cells, const bfb_label *nbr_offsets,
                                const bfb_label *nbr, const double *V_c, const double *eps,
                                const double *T_g, size_t n_p, const bfb_label *cell,
                                const double *T_p, double *work, double *T_env)
{
    if (!nbr_offsets || !nbr || !V_c || !eps || !T_g || !work || !T_env ||
        (n_p && (!cell || !T_p)))
        return BFB_EINVAL;
    double *sumT = work, *count = work + n_cells;
    memset(work, 0, 2 * n_cells * sizeof *work);
    for (size_t i = 0; i < n_p; ++i) {
        const bfb_label c = cell[i];
        if (c < 0 || (size_t)c >= n_cells) continue;
        sumT[c] += T_p[i];
        count[c] += 1;
    }
    for (size_t c = 0; c < n_cells; ++c) {
        double V = V_c[c], epsV = eps[c] * V_c[c], epsVT = epsV * T_g[c];
        double sT = sumT[c], n = count[c];
        for (bfb_label k = nbr_offsets[c]; k < nbr_offsets[c + 1]; ++k) {
            const bfb_label j = nbr[k];
            V += V_c[j];
            epsV += eps[j] * V_c[j];
            epsVT += eps[j] * V_c[j] * T_g[j];
            sT += sumT[j];
            n += count[j];
        }
        const double TgO = epsV > 0 ? epsVT / epsV : T_g[c];
        if (n > 0) {
            const double epsO = epsV / V;
            T_env[c] = epsO * TgO + (1 - epsO) * sT / n;
        } else {
            T_env[c] = TgO;
        }
    }
    return BFB_OK;
}
