/* Unit tests of phi(z) = (1 - e^-z)/z and psi(z) = (z - 1 + e^-z)/z^2 (bfbPhi.h)
 * against long-double references, over z from the subnormals to 1e3, around the
 * series limit, at negative z and at the special values. */
#include "bfbPhi.h"
#include "bfbCheck.h"

#include <float.h>
#include <math.h>

/* References in long double (64-bit significand): phi from expm1l, which has no
 * cancellation at any z; psi from its series up to z = 1 (30 terms: the next is below
 * 1e-33) and from the closed form above, where it no longer cancels. */
static long double phi_ref(long double z)
{
    return z == 0.0L ? 1.0L : -expm1l(-z) / z;
}

static long double psi_ref(long double z)
{
    if (fabsl(z) < 1.0L) {
        long double term = 0.5L, sum = 0.0L; /* (-z)^k/(k+2)! */
        for (int k = 0; k < 30; ++k) {
            sum += term;
            term *= -z / (k + 3);
        }
        return sum;
    }
    return (z + expm1l(-z)) / (z * z);
}

/* the relative error in units of DBL_EPSILON */
static double rel_err(double value, long double ref)
{
    return (double)(fabsl((long double)value - ref) / fabsl(ref)) / DBL_EPSILON;
}

int main(void)
{
    /* phi: 2 eps over z in [1e-310, 1e3], logarithmic, 400 points a decade */
    double worst = 0.0, worst_z = 0.0;
    for (int i = 0; i <= 313 * 400; ++i) {
        const double z = 1e3 * pow(10.0, -i / 400.0);
        const double e = rel_err(bfb_phi(z), phi_ref(z));
        if (e > worst) { worst = e; worst_z = z; }
    }
    printf("phi: largest error %.3f eps at z = %.6g (z in [1e-310, 1e3])\n", worst, worst_z);
    BFB_CHECK(worst <= 2.0);

    /* every double within 2000 ulp of the series limit, on both sides */
    double worst_limit = 0.0;
    double z = BFB_PHI_SERIES_LIMIT;
    for (int k = 0; k < 2000; ++k) z = nextafter(z, 0.0);
    for (int k = 0; k < 4000; ++k, z = nextafter(z, 1.0)) {
        const double e = rel_err(bfb_phi(z), phi_ref(z));
        if (e > worst_limit) worst_limit = e;
    }
    printf("phi: largest error %.3f eps within 2000 ulp of the series limit\n", worst_limit);
    BFB_CHECK(worst_limit <= 2.0);

    /* negative z (growth), down to -30 */
    double worst_negative = 0.0;
    for (int i = 0; i <= 20 * 100; ++i) {
        const double zn = -30.0 * pow(10.0, -i / 100.0);
        const double e = rel_err(bfb_phi(zn), phi_ref(zn));
        if (e > worst_negative) worst_negative = e;
    }
    printf("phi: largest error %.3f eps for z in [-30, -3e-19]\n", worst_negative);
    BFB_CHECK(worst_negative <= 2.0);

    /* special values: exact 1 at 0 and in the subnormals, 1/z far out, 0 at infinity */
    BFB_CHECK(bfb_phi(0.0) == 1.0);
    BFB_CHECK(bfb_phi(-0.0) == 1.0);
    BFB_CHECK(bfb_phi(4.9e-324) == 1.0);
    BFB_CHECK(bfb_phi(1e6) == 1e-6);
    BFB_CHECK(bfb_phi(INFINITY) == 0.0);
    BFB_CHECK(isnan(bfb_phi(NAN)));
    /* 0 < phi <= 1 and decreasing for z >= 0 */
    double previous = 1.0;
    int monotone = 1;
    for (int i = 0; i <= 1000; ++i) {
        const double zi = 1e-5 * pow(10.0, i / 125.0);
        const double p = bfb_phi(zi);
        if (!(p > 0.0 && p <= previous)) monotone = 0;
        previous = p;
    }
    BFB_CHECK(monotone);

    /* psi: round-off below the limit; above it the cancellation of (1 - phi)/z, about
     * 2 eps/z, down to round-off from z ~ 1: the error times min(z, 1) is bounded */
    double worst_series = 0.0, worst_scaled = 0.0;
    for (int i = 0; i <= 313 * 400; ++i) {
        const double zp = 1e3 * pow(10.0, -i / 400.0);
        const double e = rel_err(bfb_psi(zp), psi_ref(zp));
        if (zp < BFB_PHI_SERIES_LIMIT) {
            if (e > worst_series) worst_series = e;
        } else if (e * fmin(zp, 1.0) > worst_scaled) {
            worst_scaled = e * fmin(zp, 1.0);
        }
    }
    printf("psi: largest error %.3f eps below the series limit, %.3f eps/min(z, 1) above\n", worst_series,
           worst_scaled);
    BFB_CHECK(worst_series <= 2.0);
    BFB_CHECK(worst_scaled <= 4.0);
    BFB_CHECK(bfb_psi(0.0) == 0.5);
    BFB_CHECK(bfb_psi_from_phi(0.25, bfb_phi(0.25)) == bfb_psi(0.25));

    /* the series a vectorised loop evaluates from the coefficients is phi's, to the bit */
    BFB_CHECK(bfb_phi_series(2e-4) == bfb_phi(2e-4));
    return bfb_check_summary("physics_phi");
}
