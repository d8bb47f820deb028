/* Transport properties against published data.
 * Pure-gas viscosities at 673 K and 1 bar within 3%. Reference values, in uPa s, are the
 * low-pressure viscosities of the NIST Chemistry WebBook fluid tables (Lemmon, McLinden &
 * Friend; NIST Standard Reference Database 69) and of Incropera & DeWitt, "Fundamentals of
 * Heat and Mass Transfer", Table A.4, interpolated to 673 K and rounded to 3 digits. (Typed
 * in without network access; to be re-checked against the sources, see README.)
 * Feed mixture (CO:H2:Ar = 0.2:0.6:0.2): the library's mixture viscosity (rigorous
 * Chapman-Enskog) within 5% of two independent estimates: the Herning-Zipperer rule on the
 * measured pure-gas values (Ind. Eng. Chem. 28 (1936) 1061), and the rigorous formula coded
 * here separately from the library. No measured data for this ternary are at hand.
 * Also: conductivities are positive and ordered as in the tables (H2 highest); binary
 * diffusion coefficients are symmetric, scale as 1/p and roughly as T^1.75; the
 * mixture-averaged D of a trace species equals its binary D with the bath gas. */
#include "check.h"

int main(void) {
  bfbchem_t *c = test_create();
  const double ref_uPas[6] = {30.8 /*CO*/, 15.3 /*H2*/, 21.2 /*CH4*/, 24.3 /*H2O*/, 30.4 /*CO2*/, 42.2 /*Ar*/};
  double mu[6], lam[6];
  for (int k = 0; k < 6; ++k) {
    CHECK_RC(bfbchem_species_transport(c, k, 673.0, &mu[k], &lam[k]));
    double e = rel_diff(mu[k] * 1e6, ref_uPas[k]);
    printf("mu(%-3s, 673 K) = %6.2f uPa s, reference %5.1f, deviation %+.1f%%; lambda = %.4f W/(m K)\n",
           bfbchem_species_name(k), mu[k] * 1e6, ref_uPas[k], 100.0 * (mu[k] * 1e6 / ref_uPas[k] - 1.0), lam[k]);
    CHECK(e < 0.03, "viscosity of %s off by %.1f%%", bfbchem_species_name(k), 100 * e);
    CHECK(lam[k] > 0.0, "conductivity");
  }
  for (int k = 0; k < 6; ++k)
    if (k != BFBCHEM_H2) CHECK(lam[BFBCHEM_H2] > 3.0 * lam[k], "H2 conducts best");
  /* Reference 1 -- Herning-Zipperer on the reference pure-gas data:
   *   mu = sum x_i sqrt(M_i) mu_i / sum x_i sqrt(M_i).
   * Reference 2 -- the rigorous first-order Chapman-Enskog mixture viscosity
   *   (Hirschfelder, Curtiss & Bird 1954, Eq. 8.2-22): mu = x^T H^-1 x, with
   *   H_ii = x_i^2/mu_i + sum_{k!=i} 2 x_i x_k/mu_ik M_i M_k/(M_i+M_k)^2 (5/(3 A*_ik) + M_k/M_i),
   *   H_ik = -2 x_i x_k/mu_ik M_i M_k/(M_i+M_k)^2 (5/(3 A*_ik) - 1),
   *   which Wilke's rule approximates (Wilke is printed: +6.6% here, the reason the
   *   library uses the rigorous rule). */
  const double X[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  double num = 0, den = 0;
  for (int k = 0; k < 6; ++k) {
    num += X[k] * sqrt(bfbchem_molar_mass(c, k)) * ref_uPas[k];
    den += X[k] * sqrt(bfbchem_molar_mass(c, k));
  }
  /* Lennard-Jones data of tran.dat for the three feed species (CO, H2, Ar) */
  const int sp[3] = {BFBCHEM_CO, BFBCHEM_H2, BFBCHEM_AR};
  const double epsk[3] = {98.1, 38.0, 136.5}, sig[3] = {3.65, 2.92, 3.33};
  const double T = 673.0, kB = 1.380649e-23, NA = 6.02214076e23, PI = 3.14159265358979323846;
  double H[3][3], x[3], y[3];
  for (int i = 0; i < 3; ++i) x[i] = X[sp[i]];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) H[i][k] = 0.0;
  for (int i = 0; i < 3; ++i) {
    double Mi = bfbchem_molar_mass(c, sp[i]);
    H[i][i] += x[i] * x[i] / mu[sp[i]];
    for (int k = 0; k < 3; ++k) {
      if (k == i) continue;
      double Mk = bfbchem_molar_mass(c, sp[k]);
      double Ts = T / sqrt(epsk[i] * epsk[k]), s = 0.5 * (sig[i] + sig[k]) * 1e-10;
      double o22 = 1.16145 * pow(Ts, -0.14874) + 0.52487 * exp(-0.77320 * Ts) + 2.16178 * exp(-2.43787 * Ts);
      double o11 = 1.06036 * pow(Ts, -0.15610) + 0.19300 * exp(-0.47635 * Ts) + 1.03587 * exp(-1.52996 * Ts) +
                   1.76474 * exp(-3.89411 * Ts);
      double mi = Mi / NA, mk = Mk / NA;
      double muik = 5.0 / 16.0 * sqrt(2.0 * mi * mk / (mi + mk) * PI * kB * T) / (PI * s * s * o22);
      double f = 2.0 * x[i] * x[k] / muik * Mi * Mk / ((Mi + Mk) * (Mi + Mk));
      double As = o22 / o11;
      H[i][i] += f * (5.0 / (3.0 * As) + Mk / Mi);
      H[i][k] = -f * (5.0 / (3.0 * As) - 1.0);
    }
  }
  /* solve H y = x (Gaussian elimination, H is symmetric positive definite) */
  double A[3][4];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) A[i][k] = H[i][k];
    A[i][3] = x[i];
  }
  for (int q = 0; q < 3; ++q)
    for (int i = q + 1; i < 3; ++i) {
      double l = A[i][q] / A[q][q];
      for (int k = q; k < 4; ++k) A[i][k] -= l * A[q][k];
    }
  for (int i = 2; i >= 0; --i) {
    y[i] = A[i][3];
    for (int k = i + 1; k < 3; ++k) y[i] -= A[i][k] * y[k];
    y[i] /= A[i][i];
  }
  double mu_ce = x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  bfbchem_props_t pr;
  CHECK_RC(bfbchem_mixture_props(c, 673.0, 101325.0, X, &pr));
  printf("feed mixture at 673 K: mu = %.2f uPa s; test's Chapman-Enskog %.2f; Herning-Zipperer on "
         "reference data %.2f (%+.1f%%); Wilke %.2f (%+.1f%%); lambda = %.4f W/(m K)\n",
         pr.mu_Pa_s * 1e6, mu_ce * 1e6, num / den, 100.0 * (pr.mu_Pa_s * 1e6 / (num / den) - 1.0),
         pr.mu_wilke_Pa_s * 1e6, 100.0 * (pr.mu_wilke_Pa_s / pr.mu_Pa_s - 1.0), pr.lambda_W_mK);
  CHECK(rel_diff(pr.mu_Pa_s, mu_ce) < 1e-10, "library = independent rigorous formula: %g vs %g", pr.mu_Pa_s, mu_ce);
  CHECK(rel_diff(pr.mu_Pa_s * 1e6, num / den) < 0.05, "feed viscosity %g vs Herning-Zipperer %g", pr.mu_Pa_s * 1e6, num / den);
  /* pure-gas limit of the mixture rules */
  double Xar[6] = {0, 0, 0, 0, 0, 1};
  bfbchem_props_t par;
  CHECK_RC(bfbchem_mixture_props(c, 673.0, 101325.0, Xar, &par));
  CHECK(rel_diff(par.mu_Pa_s, mu[BFBCHEM_AR]) < 1e-12, "pure limit");
  CHECK(rel_diff(par.mu_wilke_Pa_s, mu[BFBCHEM_AR]) < 1e-12, "Wilke pure limit");
  CHECK(rel_diff(par.lambda_W_mK, lam[BFBCHEM_AR]) < 1e-12, "Mason-Saxena pure limit");
  double Dha, Dah, Dha2, Dhat;
  CHECK_RC(bfbchem_binary_diffusion(c, BFBCHEM_H2, BFBCHEM_AR, 673.0, 101325.0, &Dha));
  CHECK_RC(bfbchem_binary_diffusion(c, BFBCHEM_AR, BFBCHEM_H2, 673.0, 101325.0, &Dah));
  CHECK_RC(bfbchem_binary_diffusion(c, BFBCHEM_H2, BFBCHEM_AR, 673.0, 202650.0, &Dha2));
  CHECK_RC(bfbchem_binary_diffusion(c, BFBCHEM_H2, BFBCHEM_AR, 336.5, 101325.0, &Dhat));
  CHECK(rel_diff(Dha, Dah) < 1e-14, "symmetric");
  CHECK(rel_diff(Dha, 2.0 * Dha2) < 1e-12, "1/p");
  double expo = log(Dha / Dhat) / log(2.0);
  CHECK(expo > 1.6 && expo < 1.9, "T exponent %g", expo);
  CHECK(rel_diff(par.D_m2_s[BFBCHEM_H2], Dha) < 1e-6, "trace H2 in Ar: %g vs %g", par.D_m2_s[BFBCHEM_H2], Dha);
  /* H2-Ar at 295 K, 1 atm: 0.83 cm2/s measured (Marrero & Mason, J. Phys. Chem. Ref. Data 1
   * (1972) 3, correlation for H2-Ar); Chapman-Enskog with GRI LJ data within 10%. */
  double D295;
  CHECK_RC(bfbchem_binary_diffusion(c, BFBCHEM_H2, BFBCHEM_AR, 300.0, 101325.0, &D295));
  D295 *= pow(295.0 / 300.0, 1.75);
  printf("D(H2-Ar, 295 K, 1 atm) = %.3f cm2/s (Marrero-Mason 0.83)\n", D295 * 1e4);
  CHECK(rel_diff(D295 * 1e4, 0.83) < 0.10, "H2-Ar diffusion %g", D295 * 1e4);
  for (int k = 0; k < 6; ++k) CHECK(pr.D_m2_s[k] > 0.0 && isfinite(pr.D_m2_s[k]), "D_mix %d", k);
  bfbchem_free(c);
  return test_finish("test_transport");
}
