/* Unit tests of Re_p, Ar and the Wen-Yu U_mf (bfbFluidization.h) against hand values,
 * the printed form of the correlation and its domain. */
#include "bfbFluidization.h"
#include "bfbCheck.h"

#include <math.h>

int main(void)
{
    /* Re_p = eps rho d |u-v| / mu = 0.9*1.2*5e-4*0.5/1.8e-5 = 15 */
    BFB_CHECK_CLOSE(bfb_particle_reynolds(0.9, 1.2, 5e-4, 0.5, 1.8e-5), 15.0, 1e-14);
    BFB_CHECK(bfb_particle_reynolds(0.9, 1.2, 5e-4, 0.0, 1.8e-5) == 0.0);
    BFB_CHECK(bfb_particle_reynolds(1.0, 1.2, 5e-4, 0.5, 1.8e-5) == 1.0 * 1.2 * 5e-4 * 0.5 / 1.8e-5);
    BFB_CHECK(isnan(bfb_particle_reynolds(0.9, 1.2, 5e-4, 0.5, 0.0)));
    BFB_CHECK(isnan(bfb_particle_reynolds(1.1, 1.2, 5e-4, 0.5, 1.8e-5)));
    BFB_CHECK(isnan(bfb_particle_reynolds(0.9, -1.2, 5e-4, 0.5, 1.8e-5)));
    BFB_CHECK(isnan(bfb_particle_reynolds(0.9, 1.2, 5e-4, NAN, 1.8e-5)));
    BFB_CHECK(isnan(bfb_particle_reynolds(0.9, 1.2, INFINITY, 0.5, 1.8e-5)));

    /* Wen-Yu U_mf, sand d = 0.5 mm, rho_p = 2500, air-like gas, g = 9.81:
     *   Ar = 1.25e-10*1.2*2498.8*9.81/3.24e-10 = 11348.717
     *   Re_mf = sqrt(1135.69 + 463.02764) - 33.7 = 6.2839673
     *   U_mf = 6.2839673*1.8e-5/(1.2*5e-4) = 0.18851902 m/s */
    const double d = 5e-4, rho_g = 1.2, mu = 1.8e-5, g = 9.81;
    BFB_CHECK_CLOSE(bfb_archimedes(d, rho_g, 2500, mu, g), 11348.71666666667, 1e-13);
    BFB_CHECK_CLOSE(bfb_umf_wenyu(d, rho_g, 2500, mu, g), 0.1885190186070415, 1e-12);
    /* the printed form, where it does not cancel (Re_mf ~ 6) */
    const double Ar = bfb_archimedes(d, rho_g, 2500, mu, g);
    BFB_CHECK_CLOSE(bfb_umf_wenyu(d, rho_g, 2500, mu, g),
                    (sqrt(33.7 * 33.7 + 0.0408 * Ar) - 33.7) * mu / (rho_g * d), 1e-13);
    /* the paper's particle, 125 um at 1680 kg/m^3 in the feed gas at 673 K: a few mm/s,
     * and the argument order matters (rho_g, then rho_p) */
    const double umf = bfb_umf_wenyu(125e-6, 0.35, 1680, 3.2e-5, g);
    BFB_CHECK(umf > 0.002 && umf < 0.02);
    BFB_CHECK(isnan(bfb_umf_wenyu(125e-6, 1680, 0.35, 3.2e-5, g)));
    /* tiny particles: Re_mf -> 0.0408 Ar/67.4 with no cancellation */
    const double Ar_tiny = bfb_archimedes(1e-6, rho_g, 2500, mu, g);
    const double u_tiny = bfb_umf_wenyu(1e-6, rho_g, 2500, mu, g);
    BFB_CHECK(u_tiny > 0.0);
    BFB_CHECK_CLOSE(u_tiny * rho_g * 1e-6 / mu, 0.0408 * Ar_tiny / 67.4, 1e-9);
    /* the domain */
    BFB_CHECK(isnan(bfb_umf_wenyu(d, rho_g, 1.0, mu, g))); /* rho_p < rho_g */
    BFB_CHECK(isnan(bfb_umf_wenyu(0.0, rho_g, 2500, mu, g)));
    BFB_CHECK(isnan(bfb_umf_wenyu(d, rho_g, 2500, 0.0, g)));
    BFB_CHECK(isnan(bfb_umf_wenyu(d, rho_g, NAN, mu, g)));
    BFB_CHECK(isnan(bfb_archimedes(d, rho_g, 2500, mu, -9.81)));
    return bfb_check_summary("physics_fluidization");
}
