#include "correlations.h"

#include <math.h>

struct hn { double Dt, gammaM, DbM, Db0; };

static int hn_params(double U, double Umf, double A, double Dt, double g, struct hn *p)
{
    if (!(U > Umf) || !(Umf > 0) || !(A > 0) || !(Dt > 0)) return -1;
    p->Dt = Dt;
    p->gammaM = 0.0256 * sqrt(Dt / g) / Umf;
    p->DbM = 2.59 * pow(g, -0.2) * pow(A * (U - Umf), 0.4);
    p->Db0 = 3.77 * (U - Umf) * (U - Umf) / g;
    return 0;
}

int bfb_horio_nonaka_parameters(double U, double Umf, double A, double Dt, double g,
                                double *Db0, double *DbM, double *gammaM)
{
    struct hn p;
    const int rc = hn_params(U, Umf, A, Dt, g, &p);
    if (Db0) *Db0 = rc < 0 ? NAN : p.Db0;
    if (DbM) *DbM = rc < 0 ? NAN : p.DbM;
    if (gammaM) *gammaM = rc < 0 ? NAN : p.gammaM;
    return rc;
}

/* With s = sqrt(D/Dt) the law becomes 2 Dt s ds/dz = 0.3 (m - s^2 - gamma s),
 * m = D_bM/Dt. The roots of s^2 + gamma s - m are s1 > 0 > s2, and partial
 * fractions give the closed form
 *   A1 ln((s1 - s)/(s1 - s0)) + A2 ln((s - s2)/(s0 - s2)) = -0.3 z / (2 Dt),
 * A1 = s1/(s1-s2), A2 = -s2/(s1-s2) (A1 + A2 = 1); this is Horio & Nonaka's
 * own closed-form solution written in sqrt(D). s moves monotonically from s0
 * towards s1 (the limiting size D_l = Dt s1^2), so bisection is robust. */
double bfb_horio_nonaka(double z, double U, double Umf, double A, double Dt, double g)
{
    struct hn p;
    if (hn_params(U, Umf, A, Dt, g, &p) < 0) return NAN;
    double m = p.DbM / Dt, ga = p.gammaM;
    double root = sqrt(ga * ga + 4 * m);
    double s1 = 0.5 * (-ga + root), s2 = 0.5 * (-ga - root);
    double s0 = sqrt(p.Db0 / Dt);
    if (z <= 0 || fabs(s0 - s1) < 1e-15 * s1) return Dt * s0 * s0;
    double A1 = s1 / (s1 - s2), A2 = -s2 / (s1 - s2);
    double rhs = -0.3 * z / (2 * Dt);
    double lo = s0, hi = s1;                 /* F(lo) = rhs side 0, F -> -inf at s1 */
    for (int it = 0; it < 200; it++) {
        double s = 0.5 * (lo + hi);
        double F = A1 * log((s1 - s) / (s1 - s0)) + A2 * log((s - s2) / (s0 - s2));
        if (F > rhs) lo = s; else hi = s;
        if (fabs(hi - lo) < 1e-15 * s1) break;
    }
    double s = 0.5 * (lo + hi);
    return Dt * s * s;
}

static double hn_rhs(const struct hn *p, double D)
{
    if (D < 0) D = 0;
    return 0.3 / p->Dt * (p->DbM - D - p->gammaM * sqrt(p->Dt * D));
}

double bfb_horio_nonaka_ode(double z, double U, double Umf, double A, double Dt, double g, int steps)
{
    struct hn p;
    if (hn_params(U, Umf, A, Dt, g, &p) < 0) return NAN;
    double D = p.Db0, h = z / steps;
    for (int i = 0; i < steps; i++) {
        double k1 = hn_rhs(&p, D), k2 = hn_rhs(&p, D + 0.5 * h * k1);
        double k3 = hn_rhs(&p, D + 0.5 * h * k2), k4 = hn_rhs(&p, D + h * k3);
        D += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return D;
}

double bfb_darton(double h, double U, double Umf, double A0, double g)
{
    if (!(U > Umf)) return NAN;
    return 0.54 * pow(U - Umf, 0.4) * pow(h + 4 * sqrt(A0), 0.8) * pow(g, -0.2);
}

double bfb_rise_velocity(double db, double g)
{
    return 0.711 * sqrt(g * db);
}
