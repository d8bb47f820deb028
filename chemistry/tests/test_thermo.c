/* Thermodynamics: the parsed NASA-7 polynomials against literature values.
 * (a) cp, h and s from libbfbchem against an independent evaluation of the GRI-Mech 3.0
 *     NASA-7 polynomials written out here (coefficients of the therm.dat records, GRI-Mech
 *     3.0 thermo30.dat), 300-1000 K: within 0.1% (issue 6).
 * (b) cp against the JANAF tables (Chase, NIST-JANAF Thermochemical Tables, 4th ed., 1998),
 *     300-1000 K, and standard enthalpies of formation at 298.15 K (same source): the
 *     polynomials are fits to these tables, so they agree to a few 0.1%.
 * (c) mixture h, cp, s, g, rho are consistent with the pure-species values. */
#include "check.h"

#include <string.h>

/* CO and CH4 low-range (T < 1000 K) coefficients from GRI-Mech 3.0 thermo30.dat. */
static const double co_lo[7] = {3.57953347E+00, -6.10353680E-04, 1.01681433E-06, 9.07005884E-10,
                                -9.04424499E-13, -1.43440860E+04, 3.50840928E+00};
static const double ch4_lo[7] = {5.14987613E+00, -1.36709788E-02, 4.91800599E-05, -4.84743026E-08,
                                 1.66693956E-11, -1.02466476E+04, -4.64130376E+00};
static const double h2o_lo[7] = {4.19864056E+00, -2.03643410E-03, 6.52040211E-06, -5.48797062E-09,
                                 1.77197817E-12, -3.02937267E+04, -8.49032208E-01};
static const double R = 8.31446261815324;

static void nasa(const double *a, double T, double *cp, double *h, double *s) {
  *cp = R * (a[0] + a[1] * T + a[2] * T * T + a[3] * T * T * T + a[4] * T * T * T * T);
  *h = R * T * (a[0] + a[1] * T / 2 + a[2] * T * T / 3 + a[3] * T * T * T / 4 + a[4] * T * T * T * T / 5 + a[5] / T);
  *s = R * (a[0] * log(T) + a[1] * T + a[2] * T * T / 2 + a[3] * T * T * T / 3 + a[4] * T * T * T * T / 4 + a[6]);
}

int main(void) {
  bfbchem_t *c = test_create();
  double Tmin, Tmax;
  bfbchem_T_range(c, &Tmin, &Tmax);
  CHECK(Tmin == 300.0 && Tmax == 3500.0, "range [%g, %g]", Tmin, Tmax);
  /* (a) */
  const double *ref[3] = {co_lo, ch4_lo, h2o_lo};
  const int sp[3] = {BFBCHEM_CO, BFBCHEM_CH4, BFBCHEM_H2O};
  double worst = 0.0;
  for (int q = 0; q < 3; ++q)
    for (double T = 300.0; T < 1000.0; T += 50.0) {
      double cp, h, s, cpr, hr, sr;
      CHECK_RC(bfbchem_species_thermo(c, sp[q], T, &cp, &h, &s));
      nasa(ref[q], T, &cpr, &hr, &sr);
      double e = fmax(rel_diff(cp, cpr), fmax(rel_diff(h, hr), rel_diff(s, sr)));
      if (e > worst) worst = e;
      CHECK(e < 1e-3, "%s T=%g cp %g/%g h %g/%g", bfbchem_species_name(sp[q]), T, cp, cpr, h, hr);
    }
  printf("(a) worst relative deviation from the NASA polynomial, 300-1000 K: %.2e\n", worst);
  /* (b) JANAF cp [J/(mol K)] at 300, 500, 700, 1000 K and dHf(298.15) [kJ/mol] */
  static const struct { int k; double cp[4]; double hf; } janaf[] = {
      {BFBCHEM_CO, {29.142, 29.794, 31.171, 33.183}, -110.527},
      {BFBCHEM_H2, {28.849, 29.260, 29.441, 30.205}, 0.0},
      {BFBCHEM_CH4, {35.765, 46.342, 57.794, 71.795}, -74.873},
      {BFBCHEM_H2O, {33.596, 35.226, 37.495, 41.268}, -241.826},
      {BFBCHEM_CO2, {37.221, 44.627, 49.564, 54.308}, -393.522},
      {BFBCHEM_AR, {20.786, 20.786, 20.786, 20.786}, 0.0},
  };
  const double Tj[4] = {300.0, 500.0, 700.0, 1000.0};
  double wj = 0.0;
  for (size_t q = 0; q < sizeof janaf / sizeof janaf[0]; ++q) {
    for (int i = 0; i < 4; ++i) {
      double cp;
      CHECK_RC(bfbchem_species_thermo(c, janaf[q].k, Tj[i], &cp, NULL, NULL));
      double e = rel_diff(cp, janaf[q].cp[i]);
      /* GRI-Mech's CH4 record (Burcat, L 8/88) is not a fit to JANAF: it departs by up to
       * 2.5% near 1000 K; the other five records follow JANAF to 0.5%. */
      double tol = janaf[q].k == BFBCHEM_CH4 ? 3e-2 : 5e-3;
      if (janaf[q].k != BFBCHEM_CH4 && e > wj) wj = e;
      CHECK(e < tol, "JANAF cp %s T=%g: %g vs %g", bfbchem_species_name(janaf[q].k), Tj[i], cp, janaf[q].cp[i]);
    }
    double h298;
    /* 298.15 K is below the common 300 K range of the file (Ar starts at 300 K), so the
     * formation enthalpy is checked at 300 K minus the JANAF H(300)-H(298.15) ~ cp*1.85 K. */
    CHECK_RC(bfbchem_species_thermo(c, janaf[q].k, 300.0, NULL, &h298, NULL));
    double hf = (h298 - janaf[q].cp[0] * 1.85) * 1e-3;
    /* CH4: GRI uses dHf = -74.60 kJ/mol (a newer value than JANAF's -74.87) */
    CHECK(fabs(hf - janaf[q].hf) < (janaf[q].k == BFBCHEM_CH4 ? 0.3 : 0.1), "dHf %s: %g vs %g kJ/mol", bfbchem_species_name(janaf[q].k), hf, janaf[q].hf);
  }
  printf("(b) worst relative deviation of cp from JANAF (CO, H2, H2O, CO2, Ar), 300-1000 K: %.2e\n", wj);
  /* (c) mixture consistency at the feed */
  double X[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  bfbchem_props_t pr;
  CHECK_RC(bfbchem_mixture_props(c, 673.0, 101325.0, X, &pr));
  double M = 0.2 * 0.028010 + 0.6 * 0.002016 + 0.2 * 0.039948;
  CHECK(rel_diff(pr.M_kg_mol, M) < 1e-4, "M %g vs %g", pr.M_kg_mol, M);
  CHECK(rel_diff(pr.rho_kg_m3, 101325.0 * M / (R * 673.0)) < 1e-4, "rho %g", pr.rho_kg_m3);
  double cpm = 0, hm = 0;
  for (int k = 0; k < 6; ++k) {
    double cp, h;
    bfbchem_species_thermo(c, k, 673.0, &cp, &h, NULL);
    cpm += X[k] * cp;
    hm += X[k] * h;
  }
  CHECK(rel_diff(pr.cp_J_kgK, cpm / pr.M_kg_mol) < 1e-12, "cp mix");
  CHECK(rel_diff(pr.h_J_kg, hm / pr.M_kg_mol) < 1e-12, "h mix");
  CHECK(fabs(pr.g_J_kg - (pr.h_J_kg - 673.0 * pr.s_J_kgK)) < 1e-6 * fabs(pr.g_J_kg), "g = h - Ts");
  /* ds/dT = cp/T at fixed p, composition (finite difference) */
  bfbchem_props_t p1, p2;
  bfbchem_mixture_props(c, 672.0, 101325.0, X, &p1);
  bfbchem_mixture_props(c, 674.0, 101325.0, X, &p2);
  CHECK(rel_diff((p2.s_J_kgK - p1.s_J_kgK) / 2.0, pr.cp_J_kgK / 673.0) < 1e-5, "ds/dT = cp/T");
  CHECK(rel_diff((p2.h_J_kg - p1.h_J_kg) / 2.0, pr.cp_J_kgK) < 1e-5, "dh/dT = cp");
  printf("feed at 673 K: M = %.6f kg/mol, rho = %.5f kg/m3, cp = %.2f J/(kg K)\n", pr.M_kg_mol, pr.rho_kg_m3, pr.cp_J_kgK);
  /* range errors */
  double cp;
  CHECK(bfbchem_species_thermo(c, 0, 250.0, &cp, NULL, NULL) == BFBCHEM_ERANGE, "T below range");
  CHECK(bfbchem_species_thermo(c, 0, 4000.0, &cp, NULL, NULL) == BFBCHEM_ERANGE, "T above range");
  bfbchem_free(c);
  return test_finish("test_thermo");
}
