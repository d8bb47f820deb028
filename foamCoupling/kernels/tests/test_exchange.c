/* test_exchange.c -- conservative implicit momentum-exchange bookkeeping. */
#include "bfbExchange.h"
#include "bfbTestAssert.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long rng_state = 0x2545F4914F6CDD1DULL;
static double urand(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static void test_hand(void)
{
    /* One cell V_c = 1e-9 m3, dt = 1e-4 s, u_ref = (1, 0, 0) m/s.
     * Particle 1: K = 2e-6 kg/s, vbar = (0.2, 0, 0): J = K dt (u - vbar) = 2e-10*(0.8,0,0)
     *   = (1.6e-10, 0, 0).
     * Particle 2: K = 3e-6, vbar = (-0.5, 0.1, 0): J = 3e-10*(1.5, -0.1, 0) = (4.5e-10, -3e-11, 0).
     * A = (2e-6 + 3e-6)/1e-9 = 5000 kg/m3/s.
     * X = (6.1e-10, -3e-11, 0);  X/(V dt) = X/1e-13 = (6100, -300, 0).
     * B = A u_ref - X/(V dt) = (5000 - 6100, 300, 0) = (-1100, 300, 0) N/m3.
     * S(u) = -5000 u + B equals -(1/V) sum K (u - vbar) for every u. */
    bfb_label cell[2] = {0, 0};
    double K[2] = {2e-6, 3e-6};
    double J[6] = {1.6e-10, 0, 0, 4.5e-10, -3e-11, 0};
    double Vc[1] = {1e-9}, uref[3] = {1, 0, 0}, Sp[1], Su[3];
    bfb_exchange_stats st;
    CHECK(bfb_exchange_assemble(2, cell, K, J, 1e-4, 1, Vc, uref, Sp, Su, &st) == BFB_OK);
    CHECK_REL(Sp[0], 5000.0, 1e-15);
    CHECK_REL(Su[0], -1100.0, 1e-12);
    CHECK_REL(Su[1], 300.0, 1e-12);
    CHECK(fabs(Su[2]) < 1e-12);
    CHECK_REL(st.J_total[0], 6.1e-10, 1e-15);
    CHECK(st.n_particles_lost == 0);
    double u[3] = {0.3, -0.7, 2.0}, S[3];
    bfb_exchange_source(1, Sp, Su, u, S);
    double vb[6] = {0.2, 0, 0, -0.5, 0.1, 0};
    for (int a = 0; a < 3; ++a) {
        double lang = -(K[0] * (u[a] - vb[a]) + K[1] * (u[a] - vb[3 + a])) / 1e-9;
        CHECK_CLOSE(S[a], lang, 1e-12, 1e-9);
    }
    /* vbar recovered from J. */
    double ustar[6] = {1, 0, 0, 1, 0, 0}, vbar[6];
    CHECK(bfb_exchange_mean_particle_velocity(2, K, J, ustar, 1e-4, vbar) == BFB_OK);
    for (int q = 0; q < 6; ++q) CHECK_CLOSE(vbar[q], vb[q], 1e-12, 1e-14);
    double K0[1] = {0.0};
    CHECK(bfb_exchange_mean_particle_velocity(1, K0, J, ustar, 1e-4, vbar) == BFB_OK);
    CHECK(vbar[0] == 1.0);
    /* Invalid. */
    CHECK(bfb_exchange_assemble(2, cell, K, J, 0.0, 1, Vc, uref, Sp, Su, NULL) == BFB_EINVAL);
    K[1] = -1;
    CHECK(bfb_exchange_assemble(2, cell, K, J, 1e-4, 1, Vc, uref, Sp, Su, NULL) == BFB_EINVAL);
}

/* Random data: the gas source at u_ref gives exactly -sum J. */
static void test_conservation_random(void)
{
    enum { NP = 5000, NC = 300 };
    bfb_label *cell = malloc(NP * sizeof *cell);
    double *K = malloc(NP * sizeof *K), *J = malloc(3 * NP * sizeof *J);
    double *Vc = malloc(NC * sizeof *Vc), *uref = malloc(3 * NC * sizeof *uref);
    double *Sp = malloc(NC * sizeof *Sp), *Su = malloc(3 * NC * sizeof *Su);
    for (int trial = 0; trial < 20; ++trial) {
        double Jsum[3] = {0, 0, 0}, Jabs[3] = {0, 0, 0};
        double dt = pow(10.0, -6.0 + 3.0 * urand());
        for (int c = 0; c < NC; ++c) {
            Vc[c] = 1e-10 * (0.5 + urand());
            for (int a = 0; a < 3; ++a) uref[3 * c + a] = 4.0 * (urand() - 0.5);
        }
        for (int i = 0; i < NP; ++i) {
            cell[i] = (bfb_label)(NC * urand());
            K[i] = pow(10.0, -8.0 + 4.0 * urand());
            for (int a = 0; a < 3; ++a) {
                /* biased so the total is not a cancellation residue */
                double v = K[i] * dt * (urand() - 0.3 + 0.2 * a);
                J[3 * i + a] = v;
                Jsum[a] += v;
                Jabs[a] += fabs(v);
            }
        }
        bfb_exchange_stats st;
        CHECK(bfb_exchange_assemble(NP, cell, K, J, dt, NC, Vc, uref, Sp, Su, &st) == BFB_OK);
        double P[3];
        bfb_exchange_gas_momentum(NC, Vc, dt, Sp, Su, uref, P);
        for (int a = 0; a < 3; ++a) {
            CHECK(fabs(P[a] + Jsum[a]) <= 1e-12 * fabs(Jsum[a]));
            CHECK(fabs(P[a] + Jsum[a]) <= 1e-12 * Jabs[a]);
            CHECK_REL(st.J_total[a], Jsum[a], 1e-12);
        }
        /* Per cell as well: S_c(u_ref) V_c dt = -X_c. */
        double *X = calloc(3 * NC, sizeof *X);
        for (int i = 0; i < NP; ++i)
            for (int a = 0; a < 3; ++a) X[3 * cell[i] + a] += J[3 * i + a];
        double *S = malloc(3 * NC * sizeof *S);
        bfb_exchange_source(NC, Sp, Su, uref, S);
        for (int c = 0; c < NC; ++c)
            for (int a = 0; a < 3; ++a) {
                double scale = fabs(Sp[c] * uref[3 * c + a]) * Vc[c] * dt + fabs(X[3 * c + a]);
                CHECK(fabs(S[3 * c + a] * Vc[c] * dt + X[3 * c + a]) <= 1e-12 * scale + 1e-300);
            }
        free(X);
        free(S);
    }
    free(cell); free(K); free(J); free(Vc); free(uref); free(Sp); free(Su);
}

static void test_weighted(void)
{
    /* Three particles over four cells; particle 0 split 0.5/0.25/0.25,
     * particle 1 whole in cell 3, particle 2 lost (no entries). */
    size_t off[4] = {0, 3, 4, 4};
    bfb_label cells[4] = {0, 1, 2, 3};
    double w[4] = {0.5, 0.25, 0.25, 1.0};
    double K[3] = {4e-6, 1e-6, 7e-6};
    double J[9] = {8e-10, -4e-10, 2e-10, 1e-10, 1e-10, 1e-10, 5, 5, 5};
    double Vc[4] = {1e-9, 2e-9, 1e-9, 1e-9}, uref[12], Sp[4], Su[12];
    for (int q = 0; q < 12; ++q) uref[q] = 0.1 * q - 0.4;
    bfb_exchange_stats st;
    double dt = 1e-4;
    CHECK(bfb_exchange_assemble_weighted(3, off, cells, w, K, J, dt, 4, Vc, uref, Sp, Su, &st) ==
          BFB_OK);
    /* A_0 = 0.5*4e-6/1e-9 = 2000, A_1 = 0.25*4e-6/2e-9 = 500, A_2 = 1000, A_3 = 1000. */
    CHECK_REL(Sp[0], 2000.0, 1e-14);
    CHECK_REL(Sp[1], 500.0, 1e-14);
    CHECK_REL(Sp[2], 1000.0, 1e-14);
    CHECK_REL(Sp[3], 1000.0, 1e-14);
    CHECK(st.n_particles_lost == 1);
    CHECK(st.J_lost[0] == 5.0);
    double P[3];
    bfb_exchange_gas_momentum(4, Vc, dt, Sp, Su, uref, P);
    CHECK_REL(P[0], -(8e-10 + 1e-10), 1e-12);
    CHECK_REL(P[1], -(-4e-10 + 1e-10), 1e-12);
    CHECK_REL(P[2], -(2e-10 + 1e-10), 1e-12);
    /* With one entry of weight 1 per particle it equals the unweighted form. */
    size_t off1[3] = {0, 1, 2};
    bfb_label c1[2] = {2, 0};
    double w1[2] = {1.0, 1.0}, Sp1[4], Su1[12], Sp2[4], Su2[12];
    CHECK(bfb_exchange_assemble_weighted(2, off1, c1, w1, K, J, dt, 4, Vc, uref, Sp1, Su1, NULL) ==
          BFB_OK);
    CHECK(bfb_exchange_assemble(2, c1, K, J, dt, 4, Vc, uref, Sp2, Su2, NULL) == BFB_OK);
    for (int c = 0; c < 4; ++c) CHECK(Sp1[c] == Sp2[c]);
    for (int q = 0; q < 12; ++q) CHECK(Su1[q] == Su2[q]);
    /* Bad entries are rejected. */
    bfb_label bad[1] = {9};
    CHECK(bfb_exchange_assemble_weighted(1, off1, bad, w1, K, J, dt, 4, Vc, uref, Sp1, Su1, NULL) ==
          BFB_EINVAL);
    /* Lost particle in the one-cell form. */
    bfb_label c2[2] = {-1, 1};
    CHECK(bfb_exchange_assemble(2, c2, K, J, dt, 4, Vc, uref, Sp2, Su2, &st) == BFB_OK);
    CHECK(st.n_particles_lost == 1 && st.J_lost[1] == J[1]);
}

/* Several coupling steps with the gas solved at u_new != u_ref: with the
 * mismatch carried into the next step, the cumulative momentum given to the
 * gas equals minus the cumulative particle impulse plus the last pending
 * mismatch, to round-off. */
static void test_carry(void)
{
    enum { NP = 400, NC = 40, NSTEP = 30 };
    bfb_label cell[NP];
    double K[NP], J[3 * NP], Vc[NC], uref[3 * NC], unew[3 * NC], Sp[NC], Su[3 * NC];
    double M[3 * NC], Mprev[3 * NC], Mtot[3] = {0, 0, 0};
    double gas[3] = {0, 0, 0}, part[3] = {0, 0, 0}, scale = 0;
    memset(Mprev, 0, sizeof Mprev);
    const double dt = 1e-5;
    for (int c = 0; c < NC; ++c) Vc[c] = 1e-10 * (0.5 + urand());
    for (int q = 0; q < 3 * NC; ++q) uref[q] = urand();
    for (int n = 0; n < NSTEP; ++n) {
        for (int i = 0; i < NP; ++i) {
            cell[i] = (bfb_label)(NC * urand());
            K[i] = 1e-6 * (0.1 + urand());
            for (int a = 0; a < 3; ++a) {
                J[3 * i + a] = K[i] * dt * (urand() - 0.4);
                part[a] += J[3 * i + a];
                scale += fabs(J[3 * i + a]);
            }
        }
        CHECK(bfb_exchange_assemble(NP, cell, K, J, dt, NC, Vc, uref, Sp, Su, NULL) == BFB_OK);
        CHECK(bfb_exchange_apply_carry(NC, Vc, dt, Mprev, Su) == BFB_OK);
        for (int q = 0; q < 3 * NC; ++q) unew[q] = uref[q] + 0.2 * (urand() - 0.5); /* "solved" */
        double P[3];
        bfb_exchange_gas_momentum(NC, Vc, dt, Sp, Su, unew, P);
        for (int a = 0; a < 3; ++a) gas[a] += P[a];
        CHECK(bfb_exchange_mismatch(NC, Vc, dt, Sp, unew, uref, M, Mtot) == BFB_OK);
        memcpy(Mprev, M, sizeof M);
        memcpy(uref, unew, sizeof unew);
    }
    for (int a = 0; a < 3; ++a) {
        CHECK(fabs(gas[a] + part[a] - Mtot[a]) <= 1e-12 * scale);
        /* the pending mismatch itself is not small: the carry matters */
        CHECK(fabs(Mtot[a]) > 1e-6 * scale);
    }
}

/* 0-D stiff exchange: one gas cell (mass m_g) and one particle (m_p) with
 * K dt / m_g = 1e4.  Particle step: exact (Langevin) integration of
 * m_p dv/dt = K (u* - v) over dt; J = m_p (v_new - v).  Gas step: implicit
 * m_g (u_new - u)/dt = V_c S(u_new) with the kernel's Sp, Su, versus the
 * explicit m_g (u_new - u) = -J.  The implicit one relaxes to the common
 * velocity (m_g u0 + m_p v0)/(m_g + m_p); the explicit one blows up. */
static void test_stiff_0d(void)
{
    const double mg = 1e-12, mp = 1e-9, K = 1e-4, dt = 1e-4, Vc = 1e-9;
    const double u0 = 1.0, v0 = 0.0, ueq = (mg * u0 + mp * v0) / (mg + mp);
    double u = u0, v = v0, Mprev[3] = {0, 0, 0};
    double ue = u0, ve = v0;
    int explicit_blew_up = 0;
    for (int n = 0; n < 200; ++n) {
        /* implicit */
        double vn = u + (v - u) * exp(-K * dt / mp);
        double J[3] = {mp * (vn - v), 0, 0}, Kp[1] = {K}, Sp[1], Su[3], uref[3] = {u, 0, 0};
        bfb_label c[1] = {0};
        double V[1] = {Vc};
        CHECK(bfb_exchange_assemble(1, c, Kp, J, dt, 1, V, uref, Sp, Su, NULL) == BFB_OK);
        CHECK(bfb_exchange_apply_carry(1, V, dt, Mprev, Su) == BFB_OK);
        double un = (mg * u / dt + Su[0] * Vc) / (mg / dt + Sp[0] * Vc);
        double unew[3] = {un, 0, 0}, M[3];
        CHECK(bfb_exchange_mismatch(1, V, dt, Sp, unew, uref, M, NULL) == BFB_OK);
        Mprev[0] = M[0];
        u = un;
        v = vn;
        /* explicit */
        double vne = ue + (ve - ue) * exp(-K * dt / mp);
        ue -= mp * (vne - ve) / mg;
        ve = vne;
        if (!(fabs(ue) < 1e6)) explicit_blew_up = 1;
    }
    CHECK(isfinite(u) && isfinite(v));
    CHECK(fabs(u - ueq) < 1e-6 && fabs(v - ueq) < 1e-6);
    /* total momentum conserved up to the one pending carry */
    CHECK(fabs(mg * u + mp * v - Mprev[0] - (mg * u0 + mp * v0)) < 1e-12 * (mg + mp));
    CHECK(explicit_blew_up);
}

static void test_solids_force_to_particle_cells(void)
{
    /* A column of 5 cells 0-1-2-3-4; solids in 1 (1e-12 m3) and 2 (3e-12 m3) only.
     * Cell 0 (below the bed) gives all to 1; cell 3 (above) all to 2; cell 4 has no
     * neighbour with solids: stranded.  Totals are kept. */
    bfb_label off[6] = {0, 1, 3, 5, 7, 8};
    bfb_label nbr[8] = {1, 0, 2, 1, 3, 2, 4, 3};
    double Vs[5] = {0, 1e-12, 3e-12, 0, 0};
    double F[15] = {0, 2, 0,  0, 10, 0,  0, 20, 0,  1, 4, 0,  0, 0.5, 0};
    double moved[3], stranded[3];
    CHECK(bfb_solids_force_to_particle_cells(5, off, nbr, Vs, F, moved, stranded) == BFB_OK);
    CHECK(F[1] == 0 && F[4] == 12 && F[7] == 24 && F[6] == 1 && F[9] == 0 && F[10] == 0);
    CHECK(F[13] == 0.5 && stranded[1] == 0.5 && moved[0] == 1 && moved[1] == 6);
    /* A particle-free cell between two bed cells splits by solid volume. */
    double F2[15] = {0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0};
    double Vs2[5] = {0, 1e-12, 0, 3e-12, 0};
    F2[7] = 8;
    CHECK(bfb_solids_force_to_particle_cells(5, off, nbr, Vs2, F2, NULL, NULL) == BFB_OK);
    CHECK_REL(F2[4], 2.0, 1e-15);
    CHECK_REL(F2[10], 6.0, 1e-15);
    CHECK(F2[7] == 0);
    /* Random columns: the sum over cells is kept to round-off. */
    for (int trial = 0; trial < 100; ++trial) {
        enum { N = 50 };
        bfb_label o[N + 1], nb[2 * N];
        double V[N], G[3 * N], before[3] = {0, 0, 0}, after[3] = {0, 0, 0}, st[3];
        size_t k = 0;
        for (int c = 0; c < N; ++c) {
            o[c] = (bfb_label)k;
            if (c > 0) nb[k++] = c - 1;
            if (c < N - 1) nb[k++] = c + 1;
            V[c] = urand() < 0.4 ? 0.0 : urand() * 1e-12;
            for (int d = 0; d < 3; ++d) {
                G[3 * c + d] = urand() - 0.5;
                before[d] += G[3 * c + d];
            }
        }
        o[N] = (bfb_label)k;
        CHECK(bfb_solids_force_to_particle_cells(N, o, nb, V, G, NULL, st) == BFB_OK);
        for (int c = 0; c < N; ++c)
            for (int d = 0; d < 3; ++d) after[d] += G[3 * c + d];
        for (int d = 0; d < 3; ++d) CHECK(fabs(after[d] - before[d]) < 1e-13);
    }
    CHECK(bfb_solids_force_to_particle_cells(1, NULL, nbr, Vs, F, NULL, NULL) == BFB_EINVAL);
}

int main(void)
{
    test_hand();
    test_conservation_random();
    test_weighted();
    test_carry();
    test_stiff_0d();
    test_solids_force_to_particle_cells();
    return bfb_test_report("coupling_exchange");
}
