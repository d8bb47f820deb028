/* Equilibrium (Gibbs-energy minimisation) and thermodynamic consistency of the kinetics:
 *  - at 623, 673, 723 K and 1, 10 bar the net rates of R1 and R2 vanish relative to their
 *    forward rates at the composition the equilibrium solver finds (issue 6);
 *  - elements are conserved; the solution is the G minimum (perturbations raise G);
 *  - degenerate feeds (pure H2, pure CO, CO2 + H2O, pure Ar) return the feed;
 *  - the adiabatic (h, p) equilibrium conserves the mixture enthalpy;
 *  - the equilibrium compositions of the paper's feed are printed for the record. */
#include "check.h"

#include <string.h>

int main(void) {
  bfbchem_t *c = test_create();
  const double feed[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  const double Ts[3] = {623.0, 673.0, 723.0}, ps[2] = {1e5, 1e6};
  double worst = 0.0;
  for (int ip = 0; ip < 2; ++ip)
    for (int it = 0; it < 3; ++it) {
      double X[6], r[2], rf[2];
      CHECK_RC(bfbchem_equilibrate_TP(c, Ts[it], ps[ip], feed, X));
      CHECK_RC(bfbchem_rates(c, Ts[it], ps[ip], X, r, rf));
      double e1 = fabs(r[0]) / rf[0], e2 = fabs(r[1]) / rf[1];
      if (e1 > worst) worst = e1;
      if (e2 > worst) worst = e2;
      CHECK(e1 < 1e-8 && e2 < 1e-8, "T=%g p=%g: |r|/r_fwd = %g %g", Ts[it], ps[ip], e1, e2);
      double Y0[6], Y1[6], Z0[4], Z1[4];
      bfbchem_X_to_Y(c, feed, Y0);
      bfbchem_X_to_Y(c, X, Y1);
      bfbchem_element_mass_fractions(c, Y0, Z0);
      bfbchem_element_mass_fractions(c, Y1, Z1);
      for (int e = 0; e < 4; ++e) CHECK(fabs(Z1[e] - Z0[e]) <= 1e-12 * Z0[e], "element %d", e);
      if (ip == 0) {
        printf("equilibrium %3.0f K, 1 bar:", Ts[it]);
        for (int k = 0; k < 6; ++k) printf(" %s=%.5f", bfbchem_species_name(k), X[k]);
        printf("\n");
      }
    }
  printf("max |r_net|/r_fwd at the equilibrium compositions: %.2e\n", worst);
  /* the paper's conditions: 1 atm */
  for (int it = 0; it < 3; ++it) {
    double X[6];
    CHECK_RC(bfbchem_equilibrate_TP(c, Ts[it], 101325.0, feed, X));
    printf("equilibrium %3.0f K, 1 atm:", Ts[it]);
    for (int k = 0; k < 6; ++k) printf(" %s=%.5f", bfbchem_species_name(k), X[k]);
    printf("\n");
  }
  /* independent reference (review): element-potential solution of the same GRI-Mech 3.0
   * polynomials (therm.dat parsed separately) with scipy, 1 atm, mole fractions to 1e-8 */
  static const double ref_atm[3][6] = {
      {0.00032171, 0.08719400, 0.29686845, 0.27531124, 0.02155721, 0.31874738},
      {0.00154366, 0.13758153, 0.27536451, 0.24212687, 0.03323764, 0.31014580},
      {0.00582800, 0.19911716, 0.24793952, 0.20253123, 0.04540829, 0.29917581}};
  for (int it = 0; it < 3; ++it) {
    double Xr[6];
    CHECK_RC(bfbchem_equilibrate_TP(c, Ts[it], 101325.0, feed, Xr));
    for (int k = 0; k < 6; ++k)
      CHECK(fabs(Xr[k] - ref_atm[it][k]) < 2e-8, "T=%g %s: %.9f vs independent %.8f", Ts[it],
            bfbchem_species_name(k), Xr[k], ref_atm[it][k]);
  }
  /* minimum: perturbing along R1, R2 raises the Gibbs energy */
  double X[6];
  CHECK_RC(bfbchem_equilibrate_TP(c, 673.0, 101325.0, feed, X));
  bfbchem_props_t pe;
  bfbchem_mixture_props(c, 673.0, 101325.0, X, &pe);
  for (int j = 0; j < 2; ++j)
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      double n[6], N = 0.0, Xp[6];
      for (int k = 0; k < 6; ++k) n[k] = X[k];
      const double nu[2][6] = {{-1, -3, 1, 1, 0, 0}, {-1, 1, 0, -1, 1, 0}};
      for (int k = 0; k < 6; ++k) n[k] += sgn * 1e-5 * nu[j][k];
      for (int k = 0; k < 6; ++k) N += n[k];
      for (int k = 0; k < 6; ++k) Xp[k] = n[k] / N;
      bfbchem_props_t pp;
      bfbchem_mixture_props(c, 673.0, 101325.0, Xp, &pp);
      CHECK(pp.g_J_kg * pp.M_kg_mol * N > pe.g_J_kg * pe.M_kg_mol, "G minimum, reaction %d sign %d", j, sgn);
    }
  /* degenerate feeds */
  const double deg[4][6] = {{0, 1, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0}, {0, 0, 0, 0.5, 0.5, 0}, {0, 0, 0, 0, 0, 1}};
  for (int q = 0; q < 4; ++q) {
    double Xd[6];
    CHECK_RC(bfbchem_equilibrate_TP(c, 800.0, 101325.0, deg[q], Xd));
    for (int k = 0; k < 6; ++k) CHECK(fabs(Xd[k] - deg[q][k]) < 1e-14, "degenerate feed %d species %d: %g", q, k, Xd[k]);
  }
  /* a reverse-direction feed (dry reforming mixture) at 900 K: rates vanish too */
  const double drm[6] = {0, 0, 0.5, 0, 0.5, 0};
  double Xr[6], r[2], rf[2];
  CHECK_RC(bfbchem_equilibrate_TP(c, 900.0, 101325.0, drm, Xr));
  CHECK_RC(bfbchem_rates(c, 900.0, 101325.0, Xr, r, rf));
  CHECK(fabs(r[0]) < 1e-8 * rf[0] && fabs(r[1]) < 1e-8 * rf[1], "CH4+CO2 feed: %g %g", r[0] / rf[0], r[1] / rf[1]);
  /* extreme: 500 K and 30 bar, 900 K and 1 bar */
  CHECK_RC(bfbchem_equilibrate_TP(c, 500.0, 3e6, feed, Xr));
  CHECK_RC(bfbchem_rates(c, 500.0, 3e6, Xr, r, rf));
  CHECK(fabs(r[0]) < 1e-6 * rf[0] && fabs(r[1]) < 1e-6 * rf[1], "500 K 30 bar: %g %g", r[0] / rf[0], r[1] / rf[1]);
  CHECK_RC(bfbchem_equilibrate_TP(c, 900.0, 1e5, feed, Xr));
  CHECK_RC(bfbchem_rates(c, 900.0, 1e5, Xr, r, rf));
  CHECK(fabs(r[0]) < 1e-8 * rf[0] && fabs(r[1]) < 1e-8 * rf[1], "900 K 1 bar");
  /* adiabatic equilibrium: enthalpy conserved, and it is the T-p equilibrium at T_eq */
  double Teq, Xh[6], Xt[6];
  CHECK_RC(bfbchem_equilibrate_HP(c, 673.0, 101325.0, feed, &Teq, Xh));
  bfbchem_props_t p0, p1;
  bfbchem_mixture_props(c, 673.0, 101325.0, feed, &p0);
  bfbchem_mixture_props(c, Teq, 101325.0, Xh, &p1);
  printf("adiabatic equilibrium from 673 K: T = %.2f K, CH4 = %.4f\n", Teq, Xh[BFBCHEM_CH4]);
  CHECK(fabs(p1.h_J_kg - p0.h_J_kg) < 1e-6 * fabs(p0.h_J_kg), "h conserved: %g vs %g", p1.h_J_kg, p0.h_J_kg);
  CHECK_RC(bfbchem_equilibrate_TP(c, Teq, 101325.0, feed, Xt));
  for (int k = 0; k < 6; ++k) CHECK(fabs(Xt[k] - Xh[k]) < 1e-10, "HP = TP(T_eq)");
  CHECK(Teq > 673.0, "exothermic");
  /* robustness sweep: four feeds over the whole data range, 300-3500 K and 1e2-1e7 Pa */
  const double feeds[4][6] = {{0.2, 0.6, 0, 0, 0, 0.2}, {0.1, 0.1, 0.3, 0.2, 0.1, 0.2},
                              {0, 0, 0.5, 0, 0.5, 0}, {0.3, 0.1, 0, 0.3, 0, 0.3}};
  int nfail = 0, nrun = 0;
  for (int f = 0; f < 4; ++f)
    for (double T = 300.0; T <= 3500.0; T += 53.0)
      for (double p = 1e2; p <= 1e7; p *= 3.7) {
        double Xs[6];
        ++nrun;
        if (bfbchem_equilibrate_TP(c, T, p, feeds[f], Xs) != BFBCHEM_SUCCESS) ++nfail;
      }
  printf("equilibrium sweep: %d of %d (T, p, feed) combinations failed\n", nfail, nrun);
  CHECK(nfail == 0, "equilibrium sweep failures: %d", nfail);
  /* argument errors */
  double bad[6] = {0.2, 0.6, 0, 0, 0, 0.3};
  CHECK(bfbchem_equilibrate_TP(c, 673.0, 101325.0, bad, Xr) == BFBCHEM_ECOMP, "sum != 1");
  CHECK(bfbchem_equilibrate_TP(c, 200.0, 101325.0, feed, Xr) == BFBCHEM_ERANGE, "T range");
  CHECK(bfbchem_equilibrate_TP(c, 673.0, 1e9, feed, Xr) == BFBCHEM_ERANGE, "p range");
  bfbchem_free(c);
  return test_finish("test_equilibrium");
}
