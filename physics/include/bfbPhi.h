/* The factors of an exact linear relaxation over a step, for every component that
 * integrates one (the gas-particle exchange and the pair conduction of the DEM styles,
 * the coupling's linearised heat source):
 *     phi(z) = (1 - e^-z)/z,          phi(0) = 1,
 *     psi(z) = (z - 1 + e^-z)/z^2,    psi(0) = 1/2,
 * z = (relaxation rate) * (step), dimensionless.  A body relaxing as dy/dt = -lambda y
 * loses y0 (1 - e^-z) = y0 z phi(z) over a step h (z = lambda h); psi is the second
 * factor of the same exact step (the position drift of the exchange).
 *
 * phi is accurate to round-off for all z >= 0: below BFB_PHI_SERIES_LIMIT the Taylor
 * series to z^3 (truncation z^4/120 relative, below 7e-17 = eps/3 there), above it
 * -expm1(-z)/z (expm1 has no cancellation in 1 - e^-z).  The limit is as far as the
 * series to z^3 is exact to round-off; the z^4 term would take it to 2e-3 but costs the
 * AVX2 pair loop of heat/gran/bfb 7% a pair, whose z is about 1e-5 per DEM step.  psi
 * takes its series to z^3 below the limit (truncation z^4/360) and (1 - phi)/z above it,
 * where 1 - phi cancels: about 2 eps/z relative, 1e-12 at the limit and falling as z
 * grows.  Negative z (growth) is accepted; NaN stays NaN; phi(+inf) = 0.
 *
 * Static inline, in C11 with <math.h> only: the pair loops call phi per pair, and a
 * vectorised loop evaluates the same series from the coefficients below, in the same
 * order, so that its lanes give the scalar function's result to the bit. */
#ifndef BFB_PHI_H
#define BFB_PHI_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* |z| below this takes the series. */
#define BFB_PHI_SERIES_LIMIT 3e-4

/* phi(z) = 1 + z (C1 + z (C2 + z C3)): the coefficients (-1)^k/(k+1)! */
#define BFB_PHI_C1 (-1.0 / 2.0)
#define BFB_PHI_C2 (1.0 / 6.0)
#define BFB_PHI_C3 (-1.0 / 24.0)

/* The series of phi alone, for |z| < BFB_PHI_SERIES_LIMIT.  A vectorised form must keep
 * these operations and their order. */
static inline double bfb_phi_series(double z)
{
    return 1.0 + z * (BFB_PHI_C1 + z * (BFB_PHI_C2 + z * BFB_PHI_C3));
}

static inline double bfb_phi(double z)
{
    if (fabs(z) < BFB_PHI_SERIES_LIMIT) return bfb_phi_series(z);
    return -expm1(-z) / z;
}

/* psi(z), given phi = bfb_phi(z) (a caller that needs both computes phi once). */
static inline double bfb_psi_from_phi(double z, double phi)
{
    /* (-1)^k/(k+2)!: 1/2 - z/6 + z^2/24 - z^3/120 */
    if (fabs(z) < BFB_PHI_SERIES_LIMIT) return 0.5 + z * (-BFB_PHI_C2 + z * (-BFB_PHI_C3 + z * (-1.0 / 120.0)));
    return (1.0 - phi) / z;
}

static inline double bfb_psi(double z) { return bfb_psi_from_phi(z, bfb_phi(z)); }

#ifdef __cplusplus
}
#endif
#endif
