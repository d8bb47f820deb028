/* Cell integrator and 0-D reactors:
 *  - isothermal batch run long enough reaches the equilibrium composition within 1e-4 in
 *    mole fraction (both backends), at 623/673/723 K;
 *  - adiabatic batch reaches the (h, p) equilibrium temperature and composition;
 *  - plug flow: conversion grows with W/F and tends to equilibrium;
 *  - the two backends agree on a CFD step; the error follows the tolerance;
 *  - cells without catalyst are skipped at about no cost (timed against a real cell). */
#include "check.h"

#include <string.h>
#include <time.h>

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(void) {
  bfbchem_t *c = test_create();
  /* both backends, or Rosenbrock alone in a build without CVODE (-DBFB_CHEM_WITH_CVODE=OFF) */
  const int nbackends = bfbchem_cvode_available() ? 2 : 1;
  if (nbackends == 1) CHECK(bfbchem_set_backend(c, BFBCHEM_CVODE) == BFBCHEM_ENOBACKEND, "no CVODE");
  const double feed[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  const double P = 101325.0;
  for (int b = 0; b < nbackends; ++b) {
    CHECK_RC(bfbchem_set_backend(c, b ? BFBCHEM_CVODE : BFBCHEM_ROSENBROCK));
    CHECK_RC(bfbchem_set_tolerances(c, 1e-7, 1e-12));
    for (double T0 = 623.0; T0 <= 723.0; T0 += 50.0) {
      double X[6], Xeq[6], T = T0;
      memcpy(X, feed, sizeof X);
      bfbchem_stats_t st;
      /* 10 kg_cat per kg gas for 1000 s: the slowest relaxation (623 K) needs ~200 s */
      CHECK_RC(bfbchem_batch(c, &T, P, X, 10.0, 1000.0, 0, &st));
      CHECK_RC(bfbchem_equilibrate_TP(c, T0, P, feed, Xeq));
      double d = 0.0;
      for (int k = 0; k < 6; ++k) d = fmax(d, fabs(X[k] - Xeq[k]));
      printf("%s batch %3.0f K: max |X - X_eq| = %.2e after %ld steps (%ld rejected), element error %.1e\n",
             b ? "CVODE     " : "Rosenbrock", T0, d, st.steps, st.rejected, st.element_err);
      CHECK(d < 1e-4, "batch reaches equilibrium: %g", d);
      CHECK(st.element_err < 1e-12, "elements %g", st.element_err);
    }
    /* adiabatic batch -> (h, p) equilibrium */
    double X[6], Xh[6], T = 673.0, Teq;
    memcpy(X, feed, sizeof X);
    bfbchem_stats_t st;
    CHECK_RC(bfbchem_batch(c, &T, P, X, 10.0, 100.0, 1, &st));
    CHECK_RC(bfbchem_equilibrate_HP(c, 673.0, P, feed, &Teq, Xh));
    double d = 0.0;
    for (int k = 0; k < 6; ++k) d = fmax(d, fabs(X[k] - Xh[k]));
    printf("%s adiabatic batch: T = %.3f K (equilibrium %.3f K), max |X - X_eq| = %.2e, %ld steps\n",
           b ? "CVODE     " : "Rosenbrock", T, Teq, d, st.steps);
    CHECK(fabs(T - Teq) < 0.05 && d < 1e-4, "adiabatic batch: T %g vs %g, dX %g", T, Teq, d);
  }
  CHECK_RC(bfbchem_set_backend(c, BFBCHEM_ROSENBROCK));
  /* plug flow */
  double prevconv = -1.0, Xeq[6];
  CHECK_RC(bfbchem_equilibrate_TP(c, 673.0, P, feed, Xeq));
  for (double wf = 0.01; wf <= 100.0; wf *= 10.0) {
    double X[6];
    memcpy(X, feed, sizeof X);
    bfbchem_stats_t st;
    CHECK_RC(bfbchem_pfr(c, 673.0, P, X, wf, &st));
    double conv = 1.0 - (feed[5] / X[5]) * X[0] / feed[0];
    printf("pfr 673 K W/F = %7.2f kg s/mol: X_CH4 = %.5f, CO conversion = %.5f (%ld steps)\n", wf, X[2], conv, st.steps);
    CHECK(conv > prevconv, "conversion increases with W/F");
    prevconv = conv;
    if (wf > 50.0)
      for (int k = 0; k < 6; ++k) CHECK(fabs(X[k] - Xeq[k]) < 1e-4, "pfr -> equilibrium");
  }
  /* backends agree on a CFD step in a bed cell; tolerance scaling */
  const double Y0[6] = {0.37, 0.08, 0.0, 0.0, 0.0, 0.55};
  double Yref[6], Tr = 673.0;
  memcpy(Yref, Y0, sizeof Yref);
  CHECK_RC(bfbchem_set_tolerances(c, 1e-12, 1e-16));
  CHECK_RC(bfbchem_cell_advance(c, &Tr, P, Yref, 2500.0, 1e-2, 0, NULL));
  for (int b = 0; b < nbackends; ++b) {
    bfbchem_set_backend(c, b ? BFBCHEM_CVODE : BFBCHEM_ROSENBROCK);
    double prev = 1.0;
    for (double rt = 1e-3; rt >= 1e-9; rt *= 1e-2) {
      bfbchem_set_tolerances(c, rt, rt * 1e-3);
      double Y[6], T = 673.0;
      memcpy(Y, Y0, sizeof Y);
      bfbchem_stats_t st;
      CHECK_RC(bfbchem_cell_advance(c, &T, P, Y, 2500.0, 1e-2, 0, &st));
      double e = 0.0, ch = 0.0;
      for (int k = 0; k < 6; ++k) {
        e = fmax(e, fabs(Y[k] - Yref[k]));
        ch = fmax(ch, fabs(Yref[k] - Y0[k]));
      }
      printf("%s rtol %.0e: relative error of the step's change %.2e, %ld steps\n", b ? "CVODE     " : "Rosenbrock", rt, e / ch, st.steps);
      /* observed: Rosenbrock ~0.1 rtol, CVODE up to 1.4 rtol (review: was 200 rtol) */
      CHECK(e / ch < 10.0 * rt, "error follows tolerance: %g at rtol %g", e / ch, rt);
      CHECK(e <= prev * 1.5 + 1e-15, "error decreases with rtol");
      prev = e;
    }
  }
  bfbchem_set_backend(c, BFBCHEM_ROSENBROCK);
  bfbchem_set_tolerances(c, 1e-6, 1e-12);
  /* skipped cells */
  double Ys[6], Ts = 673.0;
  memcpy(Ys, Y0, sizeof Ys);
  bfbchem_stats_t st;
  CHECK_RC(bfbchem_cell_advance(c, &Ts, P, Ys, 0.0, 1e-5, 0, &st));
  CHECK(st.skipped == 1 && st.steps == 0 && memcmp(Ys, Y0, sizeof Ys) == 0, "skip leaves the cell alone");
  /* the best of 7 repetitions of each: a loop of ~0.5 ms is easily preempted on a
   * shared machine, and the minimum is the cost without the interruptions */
  const int N = 200000, M = 2000;
  double tskip = INFINITY, tcell = INFINITY;
  for (int rep = 0; rep < 7; ++rep) {
    double t0 = now();
    for (int i = 0; i < N; ++i) bfbchem_cell_advance(c, &Ts, P, Ys, 0.0, 1e-5, 0, &st);
    tskip = fmin(tskip, (now() - t0) / N);
    t0 = now();
    for (int i = 0; i < M; ++i) {
      memcpy(Ys, Y0, sizeof Ys);
      Ts = 673.0;
      bfbchem_cell_advance(c, &Ts, P, Ys, 2500.0, 1e-5, 0, &st);
    }
    tcell = fmin(tcell, (now() - t0) / M);
  }
  printf("cost per cell-step: skipped %.1f ns, reacting (1e-5 s, rtol 1e-6) %.2f us, ratio %.0f\n", tskip * 1e9, tcell * 1e6, tcell / tskip);
  CHECK(tskip < 0.02 * tcell, "skipped cells cost < 2%% of a reacting cell");
  /* argument errors */
  CHECK(bfbchem_cell_advance(c, &Ts, P, Ys, 1.0, -1.0, 0, &st) == BFBCHEM_EARG, "negative dt");
  CHECK(bfbchem_cell_advance(c, &Ts, P, Ys, NAN, 1e-5, 0, &st) == BFBCHEM_EARG, "NaN catalyst is not a skip");
  double Ybad[6] = {0.5, 0.6, 0, 0, 0, 0};
  CHECK(bfbchem_cell_advance(c, &Ts, P, Ybad, 1.0, 1.0, 0, &st) == BFBCHEM_ECOMP, "bad Y");
  CHECK(bfbchem_set_tolerances(c, 0.0, 1e-12) == BFBCHEM_EARG, "rtol > 0");
  bfbchem_free(c);
  return test_finish("test_integrator");
}
