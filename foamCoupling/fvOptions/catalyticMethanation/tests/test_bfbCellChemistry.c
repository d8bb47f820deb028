/* Unit test of the C core of the catalyticMethanation fvOption (bfbCellChemistry.c):
 *  - the sources conserve C, H, O, Ar and mass to round-off in the FLOW SOLVER's molar
 *    masses (OpenFOAM's chemkinToFoam values, ~2e-5 off libbfbchem's);
 *  - for a short step, R1 = rho_p (1 - eps) r_METH / 1000 (kmol/(m3 s)) at the feed;
 *  - a long step takes the cell to the T,p equilibrium, no mass fraction below 0;
 *  - catalyst-free cells are skipped, negatives clipped, bad input refused with a code. */
#include "bfbCheck.h"
#include "bfbCellChemistry.h"

#include <string.h>

/* OpenFOAM's molar masses from chemkinToFoam chem.inp therm.dat, kg/mol. */
static const double W_foam[BFBCHEM_NSP] = {28.01055e-3, 2.01594e-3, 16.04303e-3,
                                           18.01534e-3, 44.00995e-3, 39.948e-3};
/* atoms of C, H, O, Ar per molecule, libbfbchem order */
static const int atoms[BFBCHEM_NSP][4] = {{1, 0, 1, 0}, {0, 2, 0, 0}, {1, 4, 0, 0},
                                          {0, 2, 1, 0}, {1, 0, 2, 0}, {0, 0, 0, 1}};

static void feed_Y(double Y[BFBCHEM_NSP]) {
  const double X[BFBCHEM_NSP] = {0.2, 0.6, 0.0, 0.0, 0.0, 0.2};
  double m = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) m += X[i] * W_foam[i];
  for (int i = 0; i < BFBCHEM_NSP; ++i) Y[i] = X[i] * W_foam[i] / m;
}

static double rho_ideal(const double Y[BFBCHEM_NSP], double T, double p) {
  double N = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += Y[i] / W_foam[i];
  return p / (N * 8.314462618 * T);
}

/* max over the elements of |sum_i a_ki S_i/W_i| relative to the element flows in S */
static double element_imbalance(const double S[BFBCHEM_NSP]) {
  double worst = 0.0;
  for (int e = 0; e < 4; ++e) {
    double net = 0.0, scale = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      net += atoms[i][e] * S[i] / W_foam[i];
      scale += atoms[i][e] * fabs(S[i]) / W_foam[i];
    }
    if (scale > 0.0) worst = fmax(worst, fabs(net) / scale);
  }
  return worst;
}

int main(void) {
  bfbchem_t *chem = NULL;
  if (bfbchem_create(&chem, NULL, NULL, NULL)) {
    fprintf(stderr, "bfbchem_create: %s\n", bfbchem_last_error(NULL));
    return 1;
  }
  bfbchem_set_tolerances(chem, 1e-8, 1e-14);
  bfb_cellchem_t cc;
  const double rho_p = 1680.0, eps = 0.4, T = 673.0, p = 101325.0;
  BFB_CHECK(bfb_cellchem_init(&cc, chem, W_foam, rho_p, 1e-10, BFB_CELLCHEM_FROZEN, 0.0) == BFBCHEM_SUCCESS);

  /* a species mapped onto the wrong one is refused, naming it */
  {
    bfb_cellchem_t bad;
    double W[BFBCHEM_NSP];
    memcpy(W, W_foam, sizeof W);
    W[BFBCHEM_CO] = W_foam[BFBCHEM_H2];
    W[BFBCHEM_H2] = W_foam[BFBCHEM_CO];
    BFB_CHECK(bfb_cellchem_init(&bad, chem, W, rho_p, 1e-10, BFB_CELLCHEM_FROZEN, 0.0) == BFBCHEM_EARG);
    BFB_CHECK(strstr(bad.msg, "CO") != NULL);
    BFB_CHECK(bfb_cellchem_init(&bad, chem, W_foam, -1.0, 1e-10, BFB_CELLCHEM_FROZEN, 0.0) == BFBCHEM_EARG);
    BFB_CHECK(bfb_cellchem_init(&bad, chem, W_foam, rho_p, 1.0, BFB_CELLCHEM_FROZEN, 0.0) == BFBCHEM_EARG);
  }

  double Y[BFBCHEM_NSP], S[BFBCHEM_NSP], R[BFBCHEM_NRX];
  feed_Y(Y);
  const double rho = rho_ideal(Y, T, p);
  bfbchem_stats_t st;

  /* short step at the feed: the instantaneous rate of Eq. (16) */
  {
    double r[BFBCHEM_NRX];
    double N = 0.0, Xf[BFBCHEM_NSP];
    for (int i = 0; i < BFBCHEM_NSP; ++i) N += Y[i] / W_foam[i];
    for (int i = 0; i < BFBCHEM_NSP; ++i) Xf[i] = Y[i] / W_foam[i] / N;
    BFB_CHECK(bfbchem_rates(chem, T, p, Xf, r, NULL) == BFBCHEM_SUCCESS);
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, eps, rho, T, 0.0, 1e-9, S, R, &st, NULL) == BFBCHEM_SUCCESS);
    const double R1_expected = rho_p * (1.0 - eps) * r[BFBCHEM_R_METH] * 1e-3;
    printf("feed, dt = 1e-9 s: R1 = %.8g kmol/(m3 s), rho_p (1-eps) r_METH = %.8g (r_METH %.6g mol/(s kg)), R2 = %.3g\n",
           R[0], R1_expected, r[0], R[1]);
    BFB_CHECK_CLOSE(R[0], R1_expected, 1e-5);
    BFB_CHECK(fabs(R[1]) < 1e-6 * R[0]);
    BFB_CHECK(!st.skipped && st.steps > 0);
  }

  /* a CFD step: conservation in OpenFOAM's molar masses */
  {
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, eps, rho, T, 0.0, 1e-4, S, R, &st, NULL) == BFBCHEM_SUCCESS);
    double msum = 0.0, mscale = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) msum += S[i], mscale += fabs(S[i]);
    const double el = element_imbalance(S);
    printf("dt = 1e-4 s: S = (%.6g %.6g %.6g %.6g %.6g %.3g) kg/(m3 s), element imbalance %.2e, mass %.2e\n",
           S[0], S[1], S[2], S[3], S[4], S[5], el, fabs(msum) / mscale);
    BFB_CHECK(el < 1e-14);
    BFB_CHECK(fabs(msum) < 1e-14 * mscale);
    BFB_CHECK(S[BFBCHEM_AR] == 0.0);
    BFB_CHECK(S[BFBCHEM_CO] < 0.0 && S[BFBCHEM_H2] < 0.0 && S[BFBCHEM_CH4] > 0.0 && S[BFBCHEM_H2O] > 0.0);
    /* R1 is the CH4 production in kmol, R2 the CO2 production */
    BFB_CHECK_CLOSE(R[0], S[BFBCHEM_CH4] / W_foam[BFBCHEM_CH4] * 1e-3, 1e-13);
    BFB_CHECK_CLOSE(R[1], S[BFBCHEM_CO2] / W_foam[BFBCHEM_CO2] * 1e-3, 1e-13);
  }

  /* a long step: equilibrium, bounded */
  {
    const double dt = 10.0;
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, eps, rho, T, 0.0, dt, S, R, &st, NULL) == BFBCHEM_SUCCESS);
    double Yn[BFBCHEM_NSP], N = 0.0, X0[BFBCHEM_NSP], Xn[BFBCHEM_NSP], Xeq[BFBCHEM_NSP], ymin = 1.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      Yn[i] = Y[i] + S[i] * dt / (eps * rho);
      ymin = fmin(ymin, Yn[i]);
    }
    for (int i = 0; i < BFBCHEM_NSP; ++i) N += Yn[i] / W_foam[i];
    for (int i = 0; i < BFBCHEM_NSP; ++i) Xn[i] = Yn[i] / W_foam[i] / N;
    double N0 = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) N0 += Y[i] / W_foam[i];
    for (int i = 0; i < BFBCHEM_NSP; ++i) X0[i] = Y[i] / W_foam[i] / N0;
    BFB_CHECK(bfbchem_equilibrate_TP(chem, T, p, X0, Xeq) == BFBCHEM_SUCCESS);
    double d = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) d = fmax(d, fabs(Xn[i] - Xeq[i]));
    printf("dt = 10 s: max |X - X_eq| = %.2e, min Y = %.3g, %ld steps\n", d, ymin, st.steps);
    BFB_CHECK(d < 1e-6);
    BFB_CHECK(ymin >= -1e-15);
  }

  /* adiabatic integration: the source is libbfbchem's adiabatic cell step (the heat stays
   * in the gas over the step: hotter, here nearer its hot equilibrium, less CH4) */
  {
    bfb_cellchem_t ca;
    double Sa[BFBCHEM_NSP], Ra[BFBCHEM_NRX], X[BFBCHEM_NSP], Yb[BFBCHEM_NSP], Yb0[BFBCHEM_NSP];
    const double dt = 1e-3;
    BFB_CHECK(bfb_cellchem_init(&ca, chem, W_foam, rho_p, 1e-10, BFB_CELLCHEM_ADIABATIC, 0.0) == BFBCHEM_SUCCESS);
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, eps, rho, T, 0.0, dt, S, R, NULL, NULL) == BFBCHEM_SUCCESS);
    BFB_CHECK(bfb_cellchem_cell(&ca, T, p, Y, eps, rho, T, 0.0, dt, Sa, Ra, NULL, NULL) == BFBCHEM_SUCCESS);
    /* the same step directly, in libbfbchem's own masses: CH4 moles per mole of gas */
    double N = 0.0, Mb = 0.0, Ta = T;
    for (int i = 0; i < BFBCHEM_NSP; ++i) N += Y[i] / W_foam[i];
    for (int i = 0; i < BFBCHEM_NSP; ++i) X[i] = Y[i] / W_foam[i] / N;
    BFB_CHECK(bfbchem_X_to_Y(chem, X, Yb) == BFBCHEM_SUCCESS);
    memcpy(Yb0, Yb, sizeof Yb);
    for (int i = 0; i < BFBCHEM_NSP; ++i) Mb += X[i] * bfbchem_molar_mass(chem, i);
    BFB_CHECK(bfbchem_cell_advance(chem, &Ta, p, Yb, rho_p * (1 - eps) / eps, dt, 1, NULL) == BFBCHEM_SUCCESS);
    const double zeta1 = (Yb[BFBCHEM_CH4] - Yb0[BFBCHEM_CH4]) / bfbchem_molar_mass(chem, BFBCHEM_CH4) * Mb;
    printf("dt = 1e-3 s: R1 isothermal %.6g, adiabatic %.6g kmol/(m3 s) (cell reaches %.1f K)\n", R[0], Ra[0], Ta);
    BFB_CHECK(fabs(Ra[0] - R[0]) > 1e-2 * R[0]);
    BFB_CHECK_CLOSE(Ra[0], 1e-3 * eps * rho * N * zeta1 / dt, 1e-12);
    BFB_CHECK(element_imbalance(Sa) < 1e-14);
  }

  /* coupled: libbfbchem's gas + catalyst step with the cell's catalyst per gas volume
   * (rho_p (1 - eps)/eps, its heat capacity c_p times that) and h A/eps; bad input
   * refused; h A = 0 is the adiabatic gas */
  {
    bfb_cellchem_t cq, ca;
    const double dt = 1e-5, cp_p = 1000.0, hA = 9.4e7, Tcat = 672.0; /* W/(m3 K), K */
    double Sq[BFBCHEM_NSP], Rq[BFBCHEM_NRX], Sa[BFBCHEM_NSP], Ra[BFBCHEM_NRX], X[BFBCHEM_NSP];
    double Yb[BFBCHEM_NSP], Yb0[BFBCHEM_NSP];
    BFB_CHECK(bfb_cellchem_init(&cq, chem, W_foam, rho_p, 1e-10, BFB_CELLCHEM_COUPLED, cp_p) == BFBCHEM_SUCCESS);
    BFB_CHECK(bfb_cellchem_init(&ca, chem, W_foam, rho_p, 1e-10, BFB_CELLCHEM_ADIABATIC, 0.0) == BFBCHEM_SUCCESS);
    BFB_CHECK(bfb_cellchem_cell(&cq, T, p, Y, eps, rho, Tcat, hA, dt, Sq, Rq, NULL, NULL) == BFBCHEM_SUCCESS);
    double N = 0.0, Mb = 0.0, Tg = T, Tc = Tcat;
    for (int i = 0; i < BFBCHEM_NSP; ++i) N += Y[i] / W_foam[i];
    for (int i = 0; i < BFBCHEM_NSP; ++i) X[i] = Y[i] / W_foam[i] / N;
    BFB_CHECK(bfbchem_X_to_Y(chem, X, Yb) == BFBCHEM_SUCCESS);
    memcpy(Yb0, Yb, sizeof Yb);
    for (int i = 0; i < BFBCHEM_NSP; ++i) Mb += X[i] * bfbchem_molar_mass(chem, i);
    const double cat = rho_p * (1 - eps) / eps;
    BFB_CHECK(bfbchem_cell_advance_coupled(chem, &Tg, &Tc, p, Yb, cat, cp_p * cat, hA / eps, dt, NULL) == BFBCHEM_SUCCESS);
    const double zeta1 = (Yb[BFBCHEM_CH4] - Yb0[BFBCHEM_CH4]) / bfbchem_molar_mass(chem, BFBCHEM_CH4) * Mb;
    printf("coupled, dt = 1e-5 s: R1 %.6g kmol/(m3 s), gas ends at %.3f K, catalyst at %.5f K\n", Rq[0], Tg, Tc);
    BFB_CHECK_CLOSE(Rq[0], 1e-3 * eps * rho * N * zeta1 / dt, 1e-12);
    BFB_CHECK(element_imbalance(Sq) < 1e-14);
    /* the catalyst 1 K below the gas cools it: slower than the adiabatic gas alone */
    BFB_CHECK(bfb_cellchem_cell(&ca, T, p, Y, eps, rho, T, 0.0, dt, Sa, Ra, NULL, NULL) == BFBCHEM_SUCCESS);
    BFB_CHECK(Rq[0] < Ra[0]);
    BFB_CHECK(bfb_cellchem_cell(&cq, T, p, Y, eps, rho, Tcat, 0.0, dt, Sq, Rq, NULL, NULL) == BFBCHEM_SUCCESS);
    BFB_CHECK_CLOSE(Rq[0], Ra[0], 1e-14);
    BFB_CHECK(bfb_cellchem_init(&cq, chem, W_foam, rho_p, 1e-10, BFB_CELLCHEM_COUPLED, 0.0) == BFBCHEM_EARG);
    printf("coupled without heat capacity refused: %s\n", cq.msg);
    BFB_CHECK(bfb_cellchem_init(&cq, chem, W_foam, rho_p, 1e-10, BFB_CELLCHEM_COUPLED, cp_p) == BFBCHEM_SUCCESS);
    BFB_CHECK(bfb_cellchem_cell(&cq, T, p, Y, eps, rho, Tcat, -1.0, dt, Sq, Rq, NULL, NULL) == BFBCHEM_EARG);
    double one = eps, Tn = T, pn = p, rn = rho;
    long failed = 7;
    BFB_CHECK(bfb_cellchem_cells(&cq, 1, &Tn, &pn, Y, &one, &rn, NULL, NULL, dt, Sq, Rq, NULL, &failed) == BFBCHEM_EARG);
    BFB_CHECK(failed == 0);
  }

  /* catalyst-free cells, clipping, errors */
  {
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, 1.0, rho, T, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_SUCCESS);
    BFB_CHECK(st.skipped == 1 && S[0] == 0.0 && R[0] == 0.0 && st.steps == 0);
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, 1.0 - 1e-12, rho, T, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_SUCCESS);
    BFB_CHECK(st.skipped == 1);

    double Yc[BFBCHEM_NSP], y[BFBCHEM_NSP];
    memcpy(Yc, Y, sizeof Yc);
    Yc[BFBCHEM_CO2] = -1e-12;
    int cl = -5;
    BFB_CHECK(bfb_cellchem_normalise(Yc, y) == 0);
    BFB_CHECK(y[BFBCHEM_CO2] == 0.0);
    Yc[BFBCHEM_CO2] = -1e-6;
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Yc, eps, rho, T, 0.0, 1e-5, S, R, &st, &cl) == BFBCHEM_SUCCESS);
    BFB_CHECK(cl == 1 && element_imbalance(S) < 1e-14);
    for (int i = 0; i < BFBCHEM_NSP; ++i) Yc[i] = 0.0;
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Yc, eps, rho, T, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_ECOMP);
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, 0.0, rho, T, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_EARG);
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, NAN, rho, T, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_EARG);
    BFB_CHECK(bfb_cellchem_cell(&cc, T, p, Y, eps, -1.0, T, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_EARG);
    BFB_CHECK(bfb_cellchem_cell(&cc, 200.0, p, Y, eps, rho, 200.0, 0.0, 1e-5, S, R, &st, NULL) == BFBCHEM_ERANGE);
    printf("T = 200 K refused: %s\n", cc.msg);
    BFB_CHECK(strstr(cc.msg, "200") != NULL);
  }

  /* many cells: only catalyst cells counted; the failing cell is named */
  {
    enum { n = 4 };
    double Tn[n] = {T, T, T, T}, pn[n] = {p, p, p, p}, en[n] = {0.4, 1.0, 0.6, 1.0}, rn[n];
    double Yn[n * BFBCHEM_NSP], Sn[n * BFBCHEM_NSP], Rn[n * BFBCHEM_NRX];
    for (int k = 0; k < n; ++k) memcpy(Yn + BFBCHEM_NSP * k, Y, sizeof Y), rn[k] = rho;
    bfb_cellchem_totals_t tot;
    long failed = 7;
    BFB_CHECK(bfb_cellchem_cells(&cc, n, Tn, pn, Yn, en, rn, NULL, NULL, 1e-5, Sn, Rn, &tot, &failed) == BFBCHEM_SUCCESS);
    BFB_CHECK(failed == -1 && tot.cells == 2 && tot.steps > 0 && tot.clipped == 0);
    BFB_CHECK(tot.max_element_err < 1e-14);
    BFB_CHECK(Rn[2] == 0.0 && Rn[0] > Rn[4] && Rn[4] > 0.0); /* more catalyst, faster */
    Tn[2] = 5000.0;
    BFB_CHECK(bfb_cellchem_cells(&cc, n, Tn, pn, Yn, en, rn, NULL, NULL, 1e-5, Sn, Rn, &tot, &failed) == BFBCHEM_ERANGE);
    BFB_CHECK(failed == 2);
  }
  bfbchem_free(chem);
  return bfb_check_summary("test_bfbCellChemistry");
}
