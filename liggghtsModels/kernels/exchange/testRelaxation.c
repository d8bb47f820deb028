/* Unit tests of the exact relaxation kernels (bfbRelaxation.h). */
#include "bfbRelaxation.h"
#include "bfbCheck.h"
#include "bfbPhi.h"

#include <math.h>

/* v(t), x(t) of m v' = K (u - v) + F from v0, x0 = 0, in closed form (one component). */
static double v_exact(double t, double m, double K, double u, double v0, double F)
{
    const double v_inf = u + F / K;
    return v_inf + (v0 - v_inf) * exp(-K * t / m);
}
static double x_exact(double t, double m, double K, double u, double v0, double F)
{
    /* in long double: the closed form cancels for t << tau */
    const long double v_inf = (long double)u + (long double)F / K, tau = (long double)m / K;
    return (double)(v_inf * t + ((long double)v0 - v_inf) * tau * -expm1l(-(long double)t / tau));
}

int main(void)
{
    /* factors: bfbPhi.h's, continuous through its series/closed-form switch; the limits */
    double e, phi, psi, e2, phi2, psi2;
    bfb_relaxation_factors(BFB_PHI_SERIES_LIMIT * (1 - 1e-12), &e, &phi, &psi);
    bfb_relaxation_factors(BFB_PHI_SERIES_LIMIT * (1 + 1e-12), &e2, &phi2, &psi2);
    BFB_CHECK_CLOSE(phi, phi2, 1e-12);
    BFB_CHECK_CLOSE(psi, psi2, 1e-10);
    bfb_relaxation_factors(0.37, &e, &phi, &psi);
    BFB_CHECK(e == exp(-0.37) && phi == bfb_phi(0.37) && psi == bfb_psi(0.37));
    bfb_relaxation_factors(0.0, &e, &phi, &psi);
    BFB_CHECK(e == 1.0 && phi == 1.0 && psi == 0.5);
    bfb_relaxation_factors(1e6, &e, &phi, &psi);
    BFB_CHECK(e == 0.0 && isfinite(phi) && isfinite(psi));
    BFB_CHECK_CLOSE(phi, 1e-6, 1e-12);
    bfb_relaxation_factors(INFINITY, &e, &phi, &psi);
    BFB_CHECK(e == 0.0 && phi == 0.0 && psi == 0.0);

    /* One step against the closed form for constant F, dt/tau from 1e-3 to 1e3. */
    const double m = 1.7e-9, u[3] = {0.1, 0.3, -0.2}, F[3] = {0.0, -1.7e-9 * 9.81, 2e-9};
    const double ratios[] = {1e-3, 0.01, 1.0, 100.0, 1e3};
    for (unsigned r = 0; r < sizeof ratios / sizeof ratios[0]; ++r) {
        const double K = 1e-5, tau = m / K, dt = ratios[r] * tau;
        const double v0[3] = {0.5, -0.2, 0.0};
        double x[3] = {0, 0, 0}, vmid[3], v1[3], J[3];
        const double zero[3] = {0, 0, 0};
        bfb_exchange_drift(dt, m, K, u, v0, F, x, vmid);
        bfb_exchange_kick(dt, m, K, u, v0, F, F, zero, v1, J);
        for (int k = 0; k < 3; ++k) {
            BFB_CHECK_CLOSE(v1[k], v_exact(dt, m, K, u[k], v0[k], F[k]), 1e-13);
            BFB_CHECK_CLOSE(x[k], x_exact(dt, m, K, u[k], v0[k], F[k]), 1e-12);
            /* the impulse is what the relaxation gave: integral of K (u - v) dt */
            const double J_exact = m * (v_exact(dt, m, K, u[k], v0[k], F[k]) - v0[k]) - F[k] * dt;
            BFB_CHECK(fabs(J[k] - J_exact) <= 1e-12 * (fabs(J_exact) + fabs(F[k] * dt) + m * fabs(v0[k])));
        }
    }

    /* K = 0 is velocity Verlet, exactly */
    {
        const double v0[3] = {0.5, -0.2, 0.0}, f1[3] = {1e-9, 2e-9, 3e-9};
        const double dt = 1e-6;
        double x[3] = {0, 0, 0}, vmid[3], v1[3], J[3];
        const double zero[3] = {0, 0, 0};
        bfb_exchange_drift(dt, m, 0.0, u, v0, F, x, vmid);
        bfb_exchange_kick(dt, m, 0.0, u, v0, F, f1, zero, v1, J);
        for (int k = 0; k < 3; ++k) {
            BFB_CHECK_CLOSE(x[k], dt * v0[k] + 0.5 * dt * dt * F[k] / m, 1e-14);
            BFB_CHECK_CLOSE(vmid[k], v0[k] + 0.5 * dt * F[k] / m, 1e-14);
            BFB_CHECK_CLOSE(v1[k], v0[k] + 0.5 * dt * (F[k] + f1[k]) / m, 1e-14);
            BFB_CHECK(fabs(J[k]) < 1e-25);
        }
    }

    /* OU amplitude: variance sigma^2 (1 - E^2); the limits */
    BFB_CHECK_CLOSE(bfb_ou_amplitude(4.0, 1e3), 2.0, 1e-15);
    BFB_CHECK_CLOSE(bfb_ou_amplitude(4.0, 1e-8), sqrt(4.0 * 2e-8), 1e-7);
    BFB_CHECK(bfb_ou_amplitude(4.0, 0.0) == 0.0);

    /* Heat: one explicit step with the effective flow lands on the exact exponential */
    const double C = 1.7e-9 * 1000.0; /* m c, J/K */
    const double hAs[] = {1e-9, 1.7e-6, 1.7e-4, 1.7e-2};
    for (unsigned r = 0; r < sizeof hAs / sizeof hAs[0]; ++r) {
        const double hA = hAs[r], dt = 1e-4, T0 = 600.0, Tg = 673.0, q_other = 3e-7;
        const double q = bfb_exchange_heat_flow(dt, C, hA, T0, Tg, q_other);
        const double T1 = T0 + dt * (q + q_other) / C;
        const double T_inf = Tg + q_other / hA;
        BFB_CHECK_CLOSE(T1, T_inf + (T0 - T_inf) * exp(-hA * dt / C), 1e-13);
        BFB_CHECK(isfinite(q));
    }
    /* hA = 0: no exchange, whatever the other flows */
    BFB_CHECK(bfb_exchange_heat_flow(1e-4, C, 0.0, 600.0, 673.0, 1e-6) == 0.0);
    return bfb_check_summary("testRelaxation");
}
