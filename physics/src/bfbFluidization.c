/* Re_p, Ar and U_mf (Wen & Yu); see bfbFluidization.h. */
#include "bfbFluidization.h"

#include <math.h>

static int nonneg(double x) { return isfinite(x) && x >= 0.0; }
static int pos(double x) { return isfinite(x) && x > 0.0; }

double bfb_particle_reynolds(double eps_g, double rho_g, double d_p, double slip, double mu_g)
{
    if (!(nonneg(eps_g) && eps_g <= 1.0) || !nonneg(rho_g) || !nonneg(d_p) || !nonneg(slip)
        || !pos(mu_g))
        return NAN;
    return eps_g * rho_g * d_p * slip / mu_g;
}

double bfb_archimedes(double d, double rho_g, double rho_p, double mu, double g)
{
    if (!pos(d) || !pos(rho_g) || !pos(mu) || !pos(g) || !isfinite(rho_p) || !(rho_p > rho_g))
        return NAN;
    return d * d * d * rho_g * (rho_p - rho_g) * g / (mu * mu);
}

double bfb_umf_wenyu(double d, double rho_g, double rho_p, double mu, double g)
{
    const double Ar = bfb_archimedes(d, rho_g, rho_p, mu, g);
    if (isnan(Ar)) return NAN;
    const double Re_mf = 0.0408 * Ar / (sqrt(33.7 * 33.7 + 0.0408 * Ar) + 33.7);
    return Re_mf * mu / (rho_g * d);
}
