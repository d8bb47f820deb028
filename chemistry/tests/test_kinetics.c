/* Kinetics, Eqs. (16)-(23):
 *  - the analytic Jacobian (composition and T) against central finite differences, at the
 *    feed, mid-bed, near equilibrium and near the p -> 0 faces;
 *  - the p -> 0 limit: finite, continuous (rates converge as p_CO, p_H2 -> 0), bounded,
 *    and thermodynamically consistent: sign(r) = sign(1 - Q/K) everywhere, r = 0 at Q = K;
 *  - K_METH, K_WGS of the mechanism (Eqs. (20)-(21), T_ref = 598 K) against the Gibbs-energy
 *    values of therm.dat over 600-750 K;
 *  - the inlet rates at 673 K, 1 atm (printed for the record). */
#include "check.h"

#include <string.h>

static bfbchem_t *C;

static void check_jac(const char *label, double T, double p, const double X[6]) {
  double r[2], J[12], JT[2];
  CHECK_RC(bfbchem_rates_jacobian(C, T, p, X, r, J, JT));
  /* normwise check per reaction: |J_fd - J| / max_k |J_k|, so that entries much smaller
   * than the row (where the difference quotient is dominated by round-off) do not count */
  double Jfd[2][6] = {{0}}, worst = 0.0;
  for (int k = 0; k < 6; ++k) {
    double Xp[6], Xm[6], rp[2], rm[2];
    memcpy(Xp, X, sizeof Xp);
    memcpy(Xm, X, sizeof Xm);
    double h = 1e-6 * (X[k] > 1e-3 ? X[k] : 1e-3);
    if (X[k] - h < 0.0) h = X[k] > 0 ? 0.5 * X[k] : 0.0;
    if (h == 0.0) { /* species absent: the Jacobian is the one-sided (inward) derivative */
      double hf = 1e-9;
      Xp[k] += hf;
      bfbchem_rates(C, T, p, Xp, rp, NULL);
      bfbchem_rates(C, T, p, X, rm, NULL);
      for (int j = 0; j < 2; ++j) Jfd[j][k] = (rp[j] - rm[j]) / hf;
      continue;
    }
    Xp[k] += h;
    Xm[k] -= h;
    bfbchem_rates(C, T, p, Xp, rp, NULL);
    bfbchem_rates(C, T, p, Xm, rm, NULL);
    for (int j = 0; j < 2; ++j) Jfd[j][k] = (rp[j] - rm[j]) / (2 * h);
  }
  for (int j = 0; j < 2; ++j) {
    double rowmax = 1e-300;
    for (int k = 0; k < 6; ++k) rowmax = fmax(rowmax, fmax(fabs(J[j * 6 + k]), fabs(Jfd[j][k])));
    for (int k = 0; k < 6; ++k) {
      double e = fabs(Jfd[j][k] - J[j * 6 + k]) / rowmax;
      if (e > worst) worst = e;
      CHECK(e < 1e-6, "%s: dr%d/dX_%s analytic %.10g fd %.10g", label, j, bfbchem_species_name(k), J[j * 6 + k], Jfd[j][k]);
    }
  }
  /* dr/dT against central differences (review: the T column was computed but not checked) */
  for (int j = 0; j < 2; ++j) {
    double rTp[2], rTm[2], hT = 1e-2;
    bfbchem_rates(C, T + hT, p, X, rTp, NULL);
    bfbchem_rates(C, T - hT, p, X, rTm, NULL);
    double fd = (rTp[j] - rTm[j]) / (2 * hT);
    double e = fabs(fd - JT[j]) / fmax(fabs(JT[j]), 1e-300);
    if (e > worst) worst = e;
    CHECK(e < 1e-6, "%s: dr%d/dT analytic %.10g fd %.10g", label, j, JT[j], fd);
  }
  /* the species source Jacobian is nu times the rate Jacobian */
  double w[6], dw[36], dwT[6];
  CHECK_RC(bfbchem_source(C, T, p, X, w, dw, dwT));
  CHECK(fabs(dw[0 * 6 + 1] - (-J[0 * 6 + 1] - J[1 * 6 + 1])) <= 1e-12 * (fabs(dw[1]) + 1e-30), "dw_CO/dX_H2");
  CHECK(fabs(w[BFBCHEM_H2] - (-3 * r[0] + r[1])) <= 1e-12 * fabs(w[BFBCHEM_H2]) + 1e-300, "w_H2");
  printf("Jacobian %-22s worst relative deviation from FD %.2e\n", label, worst);
}

int main(void) {
  C = test_create();
  const double P = 101325.0;
  /* inlet rates */
  const double feed[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  double r[2], rf[2];
  CHECK_RC(bfbchem_rates(C, 673.0, P, feed, r, rf));
  printf("inlet rates at 673 K, 1 atm: r_METH = %.6g, r_WGS = %.6g mol/(s kg_cat)\n", r[0], r[1]);
  CHECK(r[0] > 0.1 && r[0] < 10.0 && r[1] == 0.0, "inlet rates");
  /* Eq. (16) at the feed evaluated by hand (review, Python): k_METH(673 K) = 6.1059564,
   * K_C(673 K) = 0.45101820 (T_ref = 598 K), p_CO = 0.20265, p_H2 = 0.60795 bar, DEN = 1 +
   * K_C p_CO^0.5: r_METH = 0.66788190 mol/(s kg_cat) without the p_eps regularisation, which
   * changes it by ~1e-7 relative at the feed (README, "The p -> 0 limit"). */
  CHECK(rel_diff(r[0], 0.66788190) < 1e-6, "inlet r_METH %.8g vs Eq. (16) by hand 0.66788190", r[0]);
  /* Jacobian */
  const double mid[6] = {0.12, 0.35, 0.08, 0.06, 0.02, 0.37};
  double eq[6];
  CHECK_RC(bfbchem_equilibrate_TP(C, 673.0, P, feed, eq));
  double neq[6];
  for (int k = 0; k < 6; ++k) neq[k] = 0.99 * eq[k] + 0.01 * feed[k];
  const double lowco[6] = {1e-7, 0.3, 0.2, 0.2, 0.05, 0.2499999};
  const double lowh2[6] = {0.3, 1e-7, 0.2, 0.2, 0.05, 0.2499999};
  const double argon[6] = {1e-6, 3e-6, 0, 0, 0, 1 - 4e-6};
  check_jac("feed 673 K", 673.0, P, feed);
  check_jac("mid-bed 623 K", 623.0, P, mid);
  check_jac("near equilibrium 673 K", 673.0, P, neq);
  check_jac("p_CO -> 0, 723 K", 723.0, P, lowco);
  check_jac("p_H2 -> 0, 723 K", 723.0, P, lowh2);
  check_jac("argon-filled 673 K", 673.0, P, argon);
  check_jac("30 bar 800 K", 800.0, 3e6, mid);

  /* p -> 0: finite at exactly zero, and continuous: r(p_CO = s) -> r(p_CO = 0) as s -> 0 */
  double X0[6] = {0.0, 0.3, 0.2, 0.2, 0.05, 0.25}, r0[2];
  CHECK_RC(bfbchem_rates(C, 673.0, P, X0, r0, NULL));
  CHECK(isfinite(r0[0]) && isfinite(r0[1]) && r0[0] < 0.0 && r0[1] < 0.0, "p_CO = 0: finite, reverse (CO is made): %g %g", r0[0], r0[1]);
  double prev = 1e300;
  for (double s = 1e-3; s >= 1e-12; s *= 0.1) {
    double Xs[6];
    memcpy(Xs, X0, sizeof Xs);
    Xs[0] = s;
    Xs[5] -= s;
    double rs[2];
    bfbchem_rates(C, 673.0, P, Xs, rs, NULL);
    double d = fabs(rs[0] - r0[0]) / fabs(r0[0]);
    if (s < 1.5e-12) CHECK(d < 1e-6, "continuity at p_CO -> 0: s=%g d=%g", s, d);
    CHECK(d <= prev * 1.0001, "monotone convergence");
    prev = d;
  }
  double XH[6] = {0.3, 0.0, 0.2, 0.2, 0.05, 0.25}, rH[2];
  CHECK_RC(bfbchem_rates(C, 673.0, P, XH, rH, NULL));
  CHECK(isfinite(rH[0]) && isfinite(rH[1]) && rH[0] < 0.0 && rH[1] > 0.0, "p_H2 = 0: finite, H2 is made: %g %g", rH[0], rH[1]);
  printf("p_CO = 0: r = (%.4g, %.4g); p_H2 = 0: r = (%.4g, %.4g) mol/(s kg_cat)\n", r0[0], r0[1], rH[0], rH[1]);
  /* boundedness: over many random compositions, incl. faces, |r| stays below the rate with
   * every partial pressure at its maximum and the denominators at their floor p_eps */
  double peps;
  bfbchem_get_param(C, "p_eps", &peps);
  unsigned s = 12345u;
  int sign_ok = 1, finite_ok = 1, bound_ok = 1;
  double rmax = 0.0;
  for (int it = 0; it < 20000; ++it) {
    double X[6], sum = 0.0;
    for (int k = 0; k < 6; ++k) {
      s = s * 1664525u + 1013904223u;
      double u = (s >> 8) / 16777216.0;
      X[k] = (it % 3 == 0 && k == (it / 3) % 5) ? 0.0 : u * u * u;
      sum += X[k];
    }
    for (int k = 0; k < 6; ++k) X[k] /= sum;
    double T = 500.0 + 400.0 * ((it * 7919) % 1000) / 1000.0;
    double pp = (it % 2) ? 1e5 : 3e6;
    double rr[2], Km[2], Kt[2];
    bfbchem_rates(C, T, pp, X, rr, NULL);
    bfbchem_Keq(C, T, Km, Kt);
    double pb = pp / 1e5, Q1 = 0, Q2 = 0;
    double pCO = X[0] * pb, pH2 = X[1] * pb, pCH4 = X[2] * pb, pH2O = X[3] * pb, pCO2 = X[4] * pb;
    double d1 = Kt[0] * pCO * pH2 * pH2 * pH2 - pCH4 * pH2O; /* sign of (1 - Q/K) */
    double d2 = Kt[1] * pCO * pH2O - pCO2 * pH2;
    (void)Q1; (void)Q2;
    if (!isfinite(rr[0]) || !isfinite(rr[1])) finite_ok = 0;
    if ((d1 > 0 && rr[0] < 0) || (d1 < 0 && rr[0] > 0) || (d2 > 0 && rr[1] < 0) || (d2 < 0 && rr[1] > 0)) sign_ok = 0;
    if (fabs(rr[0]) > rmax) rmax = fabs(rr[0]);
    if (fabs(rr[1]) > rmax) rmax = fabs(rr[1]);
    /* analytic bound of the regularised law: DEN >= 1, q >= p_eps, p_i <= p */
    double kk[2], KC;
    {
      double v;
      bfbchem_get_param(C, "T_ref", &v);
      double A, E;
      bfbchem_get_param(C, "k_METH.A", &A); bfbchem_get_param(C, "k_METH.E", &E);
      kk[0] = A * exp(E / (8.31446261815324 * v) * (1 - v / T));
      bfbchem_get_param(C, "k_WGS.A", &A); bfbchem_get_param(C, "k_WGS.E", &E);
      kk[1] = A * exp(E / (8.31446261815324 * v) * (1 - v / T));
      bfbchem_get_param(C, "K_C.A", &A); bfbchem_get_param(C, "K_C.E", &E);
      KC = A * exp(E / (8.31446261815324 * v) * (1 - v / T));
    }
    double b1 = kk[0] * KC * (pb * pb * pb * pb + pb * pb / Kt[0]) / (peps * peps * peps);
    double b2 = kk[1] * (pb * pb + pb * pb / Kt[1]) / sqrt(peps);
    if (fabs(rr[0]) > b1 * (1 + 1e-12) || fabs(rr[1]) > b2 * (1 + 1e-12)) bound_ok = 0;
  }
  CHECK(finite_ok, "rates finite on 20000 random states incl. faces");
  CHECK(sign_ok, "sign(r) = sign(1 - Q/K): never drives past equilibrium");
  printf("random states 500-900 K, 1-30 bar: max |r| = %.3g mol/(s kg_cat), all finite, signs consistent\n", rmax);
  CHECK(bound_ok, "|r| below the analytic bound k K_C (p^4 + p^2/K1) / p_eps^3 (R1), k (p^2 + p^2/K2) / p_eps^0.5 (R2)");

  /* equilibrium constants: mechanism vs Gibbs energies */
  double worstM = 0, worstW = 0, worstM670 = 0, Tworst = 0;
  for (double T = 600.0; T <= 750.0 + 1e-9; T += 5.0) {
    double Km[2], Kt[2];
    CHECK_RC(bfbchem_Keq(C, T, Km, Kt));
    double eM = fabs(Km[0] / Kt[0] - 1.0), eW = fabs(Km[1] / Kt[1] - 1.0);
    if (eM > worstM) { worstM = eM; Tworst = T; }
    if (T >= 670.0 && eM > worstM670) worstM670 = eM;
    if (eW > worstW) worstW = eW;
    if ((int)T % 25 == 0)
      printf("T = %3.0f K: K_METH mech/Gibbs = %.4f, K_WGS mech/Gibbs = %.4f\n", T, Km[0] / Kt[0], Km[1] / Kt[1]);
  }
  printf("600-750 K: max |K_WGS mech/Gibbs - 1| = %.2f%%, max |K_METH mech/Gibbs - 1| = %.2f%% (at %g K), "
         "%.2f%% over 670-750 K\n", 100 * worstW, 100 * worstM, Tworst, 100 * worstM670);
  CHECK(worstW < 0.06, "K_WGS within 6%% over 600-750 K: %.3f", worstW);
  /* K_METH: the printed activation term of Eq. (20), 223.1 kJ/mol, is ~4 kJ/mol steeper than
   * the van 't Hoff enthalpy of the GRI-Mech data (-217.6 kJ/mol at 600 K, -220.2 at 700 K),
   * so ln(K_mech/K_Gibbs) drifts by 0.15 over 600-750 K whatever T_ref is: the best possible
   * agreement over the whole range is ~8%. With T_ref = 598 K the deviation is 16% at 600 K,
   * 6.4% at 660 K and below 6% from 670 K up (chemistry/README.md). The default equilibrium
   * mode "thermo" uses the Gibbs values, so the kinetics are consistent either way. */
  CHECK(worstM670 < 0.06, "K_METH within 6%% over 670-750 K: %.3f", worstM670);
  CHECK(worstM < 0.17, "K_METH within 17%% over 600-750 K: %.3f", worstM);
  /* "mechanism" mode uses Eqs. (20)-(21): the driving force then vanishes at Q = K_mech */
  bfbchem_free(C);
  return test_finish("test_kinetics");
}
