/* Unit tests of the LSD contact parameters and DEM step (bfbLsd.h).  The closed forms are checked
 * against an independent numerical integration of m x'' + eta x' + k x = 0 from
 * first touch (x = 0, x' = v0) until the overlap x returns to zero. */
#include "bfbLsd.h"
#include "bfbCheck.h"

#include <math.h>

/* RK4 on the contact ODE; returns restitution, writes the duration. */
static double simulate_contact(double k, double m, double eta, double *duration)
{
    const double t_nominal = M_PI * sqrt(m / k);
    const double h = t_nominal / 200000.0;
    double x = 0.0, v = 1.0, t = 0.0;
    for (;;) {
        double k1x = v, k1v = -(eta * v + k * x) / m;
        double k2x = v + 0.5 * h * k1v, k2v = -(eta * (v + 0.5 * h * k1v) + k * (x + 0.5 * h * k1x)) / m;
        double k3x = v + 0.5 * h * k2v, k3v = -(eta * (v + 0.5 * h * k2v) + k * (x + 0.5 * h * k2x)) / m;
        double k4x = v + h * k3v, k4v = -(eta * (v + h * k3v) + k * (x + h * k3x)) / m;
        double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (t > 0.0 && xn < 0.0) {
            /* linear interpolation of the crossing inside the last step */
            const double f = x / (x - xn);
            *duration = t + f * h;
            return -(v + f * (vn - v));
        }
        x = xn; v = vn; t += h;
    }
}

static void check_pair_against_ode(double k, double m, double e)
{
    double eta;
    BFB_CHECK(bfb_lsd_damping(k, m, e, &eta) == BFB_LSD_OK);
    const double t_col = bfb_lsd_collision_time(k, m, eta);
    double duration;
    const double e_sim = simulate_contact(k, m, eta, &duration);
    BFB_CHECK_CLOSE(e_sim, e, 1e-6);
    BFB_CHECK_CLOSE(duration, t_col, 1e-5);
    BFB_CHECK_CLOSE(bfb_lsd_restitution(k, m, eta), e, 1e-12);
}

int main(void)
{
    /* The paper's base particle (Table 2): d = 0.125 mm, rho = 1680, k_n = 1000. */
    const double r = 0.0625e-3, rho = 1680.0;
    const double m = bfb_sphere_mass(r, rho);
    BFB_CHECK_CLOSE(m, 4.0 / 3.0 * M_PI * pow(0.0625e-3, 3) * 1680.0, 1e-15);
    const double m_eff = bfb_lsd_effective_mass(m, m);
    BFB_CHECK_CLOSE(m_eff, 0.5 * m, 1e-15);
    BFB_CHECK(bfb_lsd_effective_mass(m, INFINITY) == m);

    /* e = 0.9, 0.5, 0.99 and the extremes e -> 1 and e = 0.05 */
    const double es[] = {0.9, 0.5, 0.99, 0.999999, 0.05};
    for (unsigned i = 0; i < sizeof es / sizeof es[0]; ++i) check_pair_against_ode(1000.0, m_eff, es[i]);

    /* e = 1: no damping, t_col = pi sqrt(m/k) */
    double eta = -1.0;
    BFB_CHECK(bfb_lsd_damping(1000.0, m_eff, 1.0, &eta) == BFB_LSD_OK);
    BFB_CHECK(eta == 0.0);
    BFB_CHECK_CLOSE(bfb_lsd_collision_time(1000.0, m_eff, 0.0), M_PI * sqrt(m_eff / 1000.0), 1e-15);

    /* e -> 0 approaches critical damping 2 sqrt(k m) and t_col grows as sqrt(m/k)|ln e| */
    BFB_CHECK(bfb_lsd_damping(1000.0, m_eff, 1e-12, &eta) == BFB_LSD_OK);
    BFB_CHECK(eta < 2.0 * sqrt(1000.0 * m_eff));
    BFB_CHECK(eta > 0.99 * 2.0 * sqrt(1000.0 * m_eff));
    BFB_CHECK(isfinite(bfb_lsd_collision_time(1000.0, m_eff, eta)));
    BFB_CHECK(isinf(bfb_lsd_collision_time(1000.0, m_eff, 2.0 * sqrt(1000.0 * m_eff))));

    /* Very different sizes: 0.1 mm on 1.5 mm; m_eff -> small mass, and the ODE agrees. */
    const double m_small = bfb_sphere_mass(0.05e-3, rho), m_big = bfb_sphere_mass(0.75e-3, rho);
    const double m_eff_mixed = bfb_lsd_effective_mass(m_small, m_big);
    BFB_CHECK_CLOSE(m_eff_mixed, m_small / (1.0 + m_small / m_big), 1e-14);
    BFB_CHECK(m_eff_mixed < m_small && m_eff_mixed > 0.999 * m_small);
    check_pair_against_ode(1000.0, m_eff_mixed, 0.9);

    /* Pair computation: NOTES.md's t_col ~ 2.9 us for the paper's particle pair */
    bfb_lsd_parameters p = {1000.0, 1000.0 * 2.0 / 7.0, 0.9, 0.9, 0.3};
    bfb_lsd_pair pair;
    BFB_CHECK(bfb_lsd_pair_compute(&p, m, m, &pair) == BFB_LSD_OK);
    BFB_CHECK(pair.collision_time > 2.8e-6 && pair.collision_time < 3.0e-6);
    BFB_CHECK_CLOSE(pair.normal_damping_rate * pair.effective_mass, pair.normal_damping, 1e-15);
    BFB_CHECK_CLOSE(bfb_lsd_restitution(p.tangential_stiffness, pair.effective_mass, pair.tangential_damping), 0.9, 1e-12);
    bfb_lsd_pair wall;
    BFB_CHECK(bfb_lsd_pair_compute(&p, m, INFINITY, &wall) == BFB_LSD_OK);
    BFB_CHECK_CLOSE(wall.collision_time / pair.collision_time, sqrt(2.0), 1e-12);

    /* Bad input gets a status, never NaN */
    BFB_CHECK(bfb_lsd_damping(0.0, m, 0.9, &eta) == BFB_LSD_BAD_STIFFNESS);
    BFB_CHECK(bfb_lsd_damping(1000.0, m, 0.0, &eta) == BFB_LSD_BAD_RESTITUTION);
    BFB_CHECK(bfb_lsd_damping(1000.0, m, 1.2, &eta) == BFB_LSD_BAD_RESTITUTION);
    BFB_CHECK(bfb_lsd_damping(1000.0, m, NAN, &eta) == BFB_LSD_BAD_RESTITUTION);
    BFB_CHECK(bfb_lsd_damping(1000.0, -m, 0.9, &eta) == BFB_LSD_BAD_MASS);
    p.friction_coefficient = -0.1;
    BFB_CHECK(bfb_lsd_pair_compute(&p, m, m, &pair) == BFB_LSD_BAD_FRICTION);
    p.friction_coefficient = 0.3;
    BFB_CHECK(bfb_lsd_pair_compute(&p, INFINITY, INFINITY, &pair) == BFB_LSD_BAD_MASS);
    BFB_CHECK(bfb_lsd_strerror(BFB_LSD_BAD_RESTITUTION)[0] != '\0');

    /* The DEM step: t_col/dt_fraction, and the fewest sub-steps of a CFD step under it */
    const double tc = pair.collision_time;
    BFB_CHECK(bfb_lsd_step_limit(tc, 50.0) == tc / 50.0);
    const int n = bfb_lsd_substeps(2e-5, tc, 50.0);
    BFB_CHECK(n == (int)ceil(2e-5 / (tc / 50.0)));
    BFB_CHECK(2e-5 / n <= tc / 50.0 && 2e-5 / (n - 1) > tc / 50.0);
    BFB_CHECK(bfb_lsd_substeps(1.0, 12.5, 50.0) == 4); /* a whole number of limits: exact */
    BFB_CHECK(bfb_lsd_substeps(1e-9, tc, 50.0) == 1);  /* a CFD step below the limit */
    BFB_CHECK(bfb_lsd_substeps(1.0, INFINITY, 50.0) == 1); /* overdamped: no limit */
    BFB_CHECK(isnan(bfb_lsd_step_limit(0.0, 50.0)) && isnan(bfb_lsd_step_limit(tc, 0.0)));
    BFB_CHECK(bfb_lsd_substeps(0.0, tc, 50.0) == 0 && bfb_lsd_substeps(2e-5, NAN, 50.0) == 0);
    BFB_CHECK(bfb_lsd_substeps(1e10, 1e-10, 50.0) == 0); /* more than an int holds */
    return bfb_check_summary("physics_lsd");
}
