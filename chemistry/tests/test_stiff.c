/* Stiff and extreme cases (issue 6), with both backends. Each must finish with
 * non-negative, element-conserving (1e-12 relative) results, no NaN, and a step count:
 *   argon-filled start (p_CO = p_H2 = 0, then feed mixed in), pure H2, pure CO,
 *   near-equilibrium starts, 1 and 30 bar, 500-900 K, catalyst density x1e4,
 *   time steps of 1e-9 s and 10 s; isothermal and adiabatic.
 * Also: a step of 10 s with x1e4 catalyst ends at equilibrium (stability for any step). */
#include "check.h"

#include <string.h>

static double worst_elem = 0.0, worst_agree = 0.0;
static long total_steps = 0;
static int ncases = 0, icase = 0, compare = 1;
static double ros_X[64][6], ros_T[64]; /* Rosenbrock results, compared with CVODE's */

static void run(bfbchem_t *c, const char *label, double T0, double p, const double X0[6], double cat, double dt, int adiabatic) {
  double Y[6], Y0[6], T = T0;
  bfbchem_X_to_Y(c, X0, Y0);
  memcpy(Y, Y0, sizeof Y);
  bfbchem_stats_t st;
  int rc = bfbchem_cell_advance(c, &T, p, Y, cat, dt, adiabatic, &st);
  CHECK(rc == BFBCHEM_SUCCESS, "%s: %s (%s)", label, bfbchem_strerror(rc), bfbchem_last_error(c));
  int ok = isfinite(T);
  double s = 0.0;
  for (int k = 0; k < 6; ++k) {
    ok = ok && isfinite(Y[k]) && Y[k] >= 0.0;
    s += Y[k];
  }
  CHECK(ok, "%s: positive and finite", label);
  CHECK(fabs(s - 1.0) < 1e-13, "%s: sum Y = 1 + %g", label, s - 1.0);
  CHECK(st.element_err < 1e-12, "%s: element error %g", label, st.element_err);
  /* elements recomputed here, not taken from the library's own st.element_err (review):
   * moles of C, H, O, Ar per kg of gas, before and after */
  {
    static const int el[6][4] = {{1, 0, 1, 0}, {0, 2, 0, 0}, {1, 4, 0, 0}, {0, 2, 1, 0}, {1, 0, 2, 0}, {0, 0, 0, 1}};
    double e0[4] = {0}, e1[4] = {0}, ee = 0.0;
    for (int k = 0; k < 6; ++k)
      for (int e = 0; e < 4; ++e) {
        e0[e] += Y0[k] / bfbchem_molar_mass(c, k) * el[k][e];
        e1[e] += Y[k] / bfbchem_molar_mass(c, k) * el[k][e];
      }
    for (int e = 0; e < 4; ++e)
      if (e0[e] > 0.0) ee = fmax(ee, fabs(e1[e] - e0[e]) / e0[e]); else ee = fmax(ee, e1[e]);
    CHECK(ee < 1e-12, "%s: element moles change by %g (independent check)", label, ee);
  }
  if (st.element_err > worst_elem) worst_elem = st.element_err;
  total_steps += st.steps;
  ++ncases;
  double X[6];
  bfbchem_Y_to_X(c, Y, X);
  /* the two backends must agree (both at rtol 1e-6) */
  if (compare && icase < 64) {
    if (bfbchem_get_backend(c) == BFBCHEM_ROSENBROCK) {
      memcpy(ros_X[icase], X, sizeof X);
      ros_T[icase] = T;
    } else {
      double d = fabs(T - ros_T[icase]) / T;
      for (int k = 0; k < 6; ++k) d = fmax(d, fabs(X[k] - ros_X[icase][k]));
      if (d > worst_agree) worst_agree = d;
      CHECK(d < 1e-4, "%s: backends differ by %g", label, d);
    }
  }
  ++icase;
  printf("%-10s %-40s T %6.1f->%7.2f K  steps %6ld rej %4ld  elem %.1e  X_CH4 %.5f\n",
         bfbchem_get_backend(c) == BFBCHEM_CVODE ? "CVODE" : "Rosenbrock", label, T0, T, st.steps, st.rejected,
         st.element_err, X[BFBCHEM_CH4]);
}

int main(void) {
  bfbchem_t *c = test_create();
  /* both backends, or Rosenbrock alone in a build without CVODE (-DBFB_CHEM_WITH_CVODE=OFF) */
  const int nbackends = bfbchem_cvode_available() ? 2 : 1;
  if (nbackends == 1) CHECK(bfbchem_set_backend(c, BFBCHEM_CVODE) == BFBCHEM_ENOBACKEND, "no CVODE");
  const double feed[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  const double argon[6] = {0, 0, 0, 0, 0, 1};
  const double h2[6] = {0, 1, 0, 0, 0, 0}, co[6] = {1, 0, 0, 0, 0, 0};
  double earlyfeed[6]; /* the first feed reaching an argon-filled cell */
  for (int k = 0; k < 6; ++k) earlyfeed[k] = 1e-6 * feed[k] + (k == 5 ? 1.0 - 1e-6 : 0.0);
  const double rho_cat = 2500.0; /* kg_cat per m3 gas: 1680 kg/m3 particles at eps_g = 0.4 */
  for (int b = 0; b < nbackends; ++b) {
    icase = 0;
    CHECK_RC(bfbchem_set_backend(c, b ? BFBCHEM_CVODE : BFBCHEM_ROSENBROCK));
    CHECK_RC(bfbchem_set_tolerances(c, 1e-6, 1e-12));
    char lab[96];
    run(c, "argon-filled, 1e-5 s", 673, 101325, argon, rho_cat, 1e-5, 0);
    run(c, "argon + 1e-6 feed, 1e-5 s", 673, 101325, earlyfeed, rho_cat, 1e-5, 0);
    run(c, "argon + 1e-6 feed, 10 s", 673, 101325, earlyfeed, rho_cat, 10.0, 0);
    run(c, "pure H2, 1e-2 s", 673, 101325, h2, rho_cat, 1e-2, 0);
    run(c, "pure CO, 1e-2 s", 673, 101325, co, rho_cat, 1e-2, 0);
    /* the p_H2 = 0 (and p_CO = 0) face with CH4 + H2O present: the regularised reverse rate
     * of Eq. (16) is ~1e13 mol/(s kg_cat) there, a transient of ~1e-22 s (review: Rosenbrock
     * used to give up at t = 0 with "step size underflow" when h < 1e-16 dt) */
    const double noh2[6] = {0, 0, 0.2, 0.4, 0.2, 0.2};
    run(c, "p_H2 = p_CO = 0, CH4+H2O, 850 K 30 bar, 10 s", 850, 3e6, noh2, rho_cat, 10.0, 0);
    run(c, "p_H2 = p_CO = 0, adiabatic, x1e4, 10 s", 850, 3e6, noh2, rho_cat * 1e4, 10.0, 1);
    double Xeq[6], Xn[6];
    for (double T = 500.0; T <= 900.0; T += 100.0)
      for (int ip = 0; ip < 2; ++ip) {
        double p = ip ? 3e6 : 1e5;
        snprintf(lab, sizeof lab, "feed %3.0f K %2.0f bar, 1e-2 s", T, p / 1e5);
        run(c, lab, T, p, feed, rho_cat, 1e-2, 0);
        CHECK_RC(bfbchem_equilibrate_TP(c, T, p, feed, Xeq));
        for (int k = 0; k < 6; ++k) Xn[k] = (1.0 - 1e-6) * Xeq[k] + 1e-6 * feed[k];
        snprintf(lab, sizeof lab, "near-eq %3.0f K %2.0f bar, 10 s", T, p / 1e5);
        run(c, lab, T, p, Xn, rho_cat, 10.0, 0);
        /* a near-equilibrium start stays at (and relaxes to) the equilibrium */
        double Yq[6], Xq[6], Tq = T;
        bfbchem_X_to_Y(c, Xn, Yq);
        CHECK_RC(bfbchem_cell_advance(c, &Tq, p, Yq, rho_cat, 10.0, 0, NULL));
        bfbchem_Y_to_X(c, Yq, Xq);
        double dq = 0.0;
        for (int k = 0; k < 6; ++k) dq = fmax(dq, fabs(Xq[k] - Xeq[k]));
        CHECK(dq < 1e-5, "%s: |X - X_eq| = %g", lab, dq);
      }
    run(c, "feed, catalyst x1e4, 1e-9 s", 673, 101325, feed, rho_cat * 1e4, 1e-9, 0);
    run(c, "feed, catalyst x1e4, 1e-5 s", 673, 101325, feed, rho_cat * 1e4, 1e-5, 0);
    run(c, "feed, catalyst x1e4, 10 s", 673, 101325, feed, rho_cat * 1e4, 10.0, 0);
    run(c, "feed 30 bar 900 K, x1e4, 10 s", 900, 3e6, feed, rho_cat * 1e4, 10.0, 0);
    run(c, "feed, 1e-9 s", 673, 101325, feed, rho_cat, 1e-9, 0);
    run(c, "feed, 10 s", 673, 101325, feed, rho_cat, 10.0, 0);
    run(c, "adiabatic feed, 1e-5 s", 673, 101325, feed, rho_cat, 1e-5, 1);
    run(c, "adiabatic feed, x1e4, 10 s", 673, 101325, feed, rho_cat * 1e4, 10.0, 1);
    run(c, "adiabatic feed 30 bar 500 K, 10 s", 500, 3e6, feed, rho_cat, 10.0, 1);
    /* a 10 s step with x1e4 catalyst must land on the equilibrium */
    double Y[6], X[6], T = 673.0;
    bfbchem_X_to_Y(c, feed, Y);
    CHECK_RC(bfbchem_cell_advance(c, &T, 101325, Y, rho_cat * 1e4, 10.0, 0, NULL));
    bfbchem_Y_to_X(c, Y, X);
    CHECK_RC(bfbchem_equilibrate_TP(c, 673.0, 101325, feed, Xeq));
    double d = 0.0;
    for (int k = 0; k < 6; ++k) d = fmax(d, fabs(X[k] - Xeq[k]));
    CHECK(d < 1e-5, "long stiff step reaches equilibrium: %g", d);
  }
  /* loose tolerances: positivity and element conservation do not depend on them. The
   * Rosenbrock backend runs at rtol 1e-2; CVODE at 1e-3 -- at 1e-2 its BDF steps on the
   * x1e4-catalyst cells wander far outside the feasible set and it may exhaust its step
   * limit (README, "Integrator"). */
  compare = 0;
  for (int b = 0; b < nbackends; ++b) {
    CHECK_RC(bfbchem_set_backend(c, b ? BFBCHEM_CVODE : BFBCHEM_ROSENBROCK));
    CHECK_RC(bfbchem_set_tolerances(c, b ? 1e-3 : 1e-2, b ? 1e-5 : 1e-4));
    run(c, "loose rtol: argon + 1e-6 feed, 10 s", 673, 101325, earlyfeed, rho_cat, 10.0, 0);
    run(c, "loose rtol: feed, x1e4, 10 s", 673, 101325, feed, rho_cat * 1e4, 10.0, 0);
    run(c, "loose rtol: feed 500 K 30 bar, 10 s", 500, 3e6, feed, rho_cat, 10.0, 0);
    run(c, "loose rtol: adiabatic feed, x1e4, 10 s", 673, 101325, feed, rho_cat * 1e4, 10.0, 1);
  }
  printf("stiff cases: %d runs, %ld steps in all, worst element-conservation error %.2e, "
         "max difference Rosenbrock-CVODE %.2e\n", ncases, total_steps, worst_elem, worst_agree);
  bfbchem_free(c);
  return test_finish("test_stiff");
}
