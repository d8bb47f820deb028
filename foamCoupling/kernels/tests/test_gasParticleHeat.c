/* Unit tests of bfbGasParticleHeat.h: the gas source reproduces minus the particles' heat
 * at the reference temperature, the distributed mismatch closes the energy balance, and
 * the Table 1 environment temperature on a 3-cell line. */
#include "bfbGasParticleHeat.h"
#include "bfbVoidage.h"
#include "bfbTestAssert.h"

int main(void)
{
    /* Two cells of 1e-9 m3; particles 0,1 in cell 0, particle 2 in cell 1, 3 elsewhere. */
    const bfb_label cell[4] = {0, 0, 1, -1};
    const double hA[4] = {1e-4, 3e-4, 2e-4, 5e-4};      /* W/K */
    const double Q[4] = {2e-9, -1e-9, 4e-9, 7e-9};      /* J */
    const double V[2] = {1e-9, 1e-9}, Tref[2] = {673.0, 700.0}, dt = 2e-5;
    double A[2], B[2], Qt;
    size_t offs1[5];
    bfb_label cells1[4];
    double w1[4];
    CHECK(bfb_particle_weights_centre(4, cell, 2, offs1, cells1, w1) == BFB_OK);
    CHECK(offs1[4] == 3 && offs1[3] == 3);
    CHECK(bfb_heat_exchange_assemble_weighted(4, offs1, cells1, w1, hA, Q, dt, 2, V, Tref, A, B,
                                              &Qt) == BFB_OK);
    CHECK_CLOSE(Qt, 5e-9, 1e-15, 0);
    /* at T = T_ref the gas loses exactly what its cell's particles received */
    CHECK_CLOSE((B[0] - A[0] * Tref[0]) * V[0] * dt, -(2e-9 - 1e-9), 1e-9, 1e-22);
    CHECK_CLOSE((B[1] - A[1] * Tref[1]) * V[1] * dt, -4e-9, 1e-9, 1e-22);
    CHECK_CLOSE(A[0], 4e-4 / 1e-9, 1e-14, 0);

    /* energy closure: gas at a new temperature receives S V dt; the particles get the
     * difference distributed by hA, so gas + particles = 0 */
    const double Tnew[2] = {680.0, 690.0};
    double Dc[2], work[4], Dp[4];
    double gas = 0;
    for (int c = 0; c < 2; ++c) {
        gas += (B[c] - A[c] * Tnew[c]) * V[c] * dt;
        Dc[c] = A[c] * (Tnew[c] - Tref[c]) * V[c] * dt;
    }
    CHECK(bfb_heat_distribute_weighted(4, offs1, cells1, w1, hA, 2, Dc, work, Dp) == BFB_OK);
    const double particles = (Q[0] + Dp[0]) + (Q[1] + Dp[1]) + (Q[2] + Dp[2]);
    CHECK_CLOSE(gas + particles, 0.0, 0, 1e-20);
    CHECK_CLOSE(Dp[1] / Dp[0], 3.0, 1e-13, 0);
    CHECK(Dp[3] == 0.0);

    /* Divided: particle 1 sits 1/4 in cell 0 and 3/4 in cell 1; the same closure, and each
     * cell's coefficient holds the particles' weighted hA */
    {
        const size_t offs[5] = {0, 1, 3, 4, 4};
        const bfb_label cells[4] = {0, 0, 1, 1};
        const double w[4] = {1.0, 0.25, 0.75, 1.0};
        CHECK(bfb_heat_exchange_assemble_weighted(4, offs, cells, w, hA, Q, dt, 2, V, Tref, A, B,
                                                  &Qt) == BFB_OK);
        CHECK_CLOSE(A[0] * V[0], 1e-4 + 0.25 * 3e-4, 1e-14, 0);
        CHECK_CLOSE(A[1] * V[1], 0.75 * 3e-4 + 2e-4, 1e-14, 0);
        double g0 = 0;
        for (int c = 0; c < 2; ++c) g0 += (B[c] - A[c] * Tref[c]) * V[c] * dt;
        CHECK_CLOSE(g0, -Qt, 1e-12, 0);
        gas = 0;
        for (int c = 0; c < 2; ++c) {
            gas += (B[c] - A[c] * Tnew[c]) * V[c] * dt;
            Dc[c] = A[c] * (Tnew[c] - Tref[c]) * V[c] * dt;
        }
        CHECK(bfb_heat_distribute_weighted(4, offs, cells, w, hA, 2, Dc, work, Dp) == BFB_OK);
        double received = 0;
        for (int i = 0; i < 3; ++i) received += Q[i] + Dp[i];
        CHECK_CLOSE(gas + received, 0.0, 0, 1e-20);
        CHECK(Dp[3] == 0.0);
    }

    /* Environment temperature on a line of 3 cells (0-1-2), particles in cell 0 only */
    const bfb_label offs[4] = {0, 1, 3, 4}, nbr[4] = {1, 0, 2, 1};
    const double V3[3] = {1, 1, 2}, eps[3] = {0.4, 1.0, 1.0}, Tg[3] = {600, 700, 800};
    const bfb_label pc[2] = {0, 0};
    const double Tp[2] = {500, 540};
    double Tenv[3], w[6];
    CHECK(bfb_environment_temperature(3, offs, nbr, V3, eps, Tg, 2, pc, Tp, w, Tenv) == BFB_OK);
    /* cell 0: O = {0,1}: eps_O = 1.4/2, T_g,O = (0.4*600 + 700)/1.4, T_p = 520 */
    CHECK_CLOSE(Tenv[0], 0.7 * ((240.0 + 700.0) / 1.4) + 0.3 * 520.0, 1e-14, 0);
    /* cell 1: O = {0,1,2}: eps_O = (0.4 + 1 + 2)/4 */
    CHECK_CLOSE(Tenv[1], 0.85 * ((240.0 + 700.0 + 1600.0) / 3.4) + 0.15 * 520.0, 1e-14, 0);
    /* cell 2: O = {1,2}, no particle: the gas mean */
    CHECK_CLOSE(Tenv[2], (700.0 + 1600.0) / 3.0, 1e-14, 0);
    CHECK(bfb_heat_exchange_assemble_weighted(4, offs1, cells1, w1, hA, Q, 0.0, 2, V, Tref, A, B,
                                              NULL) == BFB_EINVAL);
    return bfb_test_report("gasParticleHeat");
}
