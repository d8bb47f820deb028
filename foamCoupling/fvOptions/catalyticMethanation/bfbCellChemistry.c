/* bfbCellChemistry.c -- see bfbCellChemistry.h. */
#include "bfbCellChemistry.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* nu[i][R]: R1 CO + 3 H2 -> CH4 + H2O (Eq. (16)), R2 CO + H2O -> CO2 + H2 (Eq. (17)). */
static const double nu[BFBCHEM_NSP][BFBCHEM_NRX] = {
    {-1.0, -1.0}, /* CO  */
    {-3.0, 1.0},  /* H2  */
    {1.0, 0.0},   /* CH4 */
    {1.0, -1.0},  /* H2O */
    {0.0, 1.0},   /* CO2 */
    {0.0, 0.0}    /* AR  */
};

int bfb_cellchem_init(bfb_cellchem_t *cc, bfbchem_t *chem, const double W_kg_mol[BFBCHEM_NSP],
                      double rho_p_kg_m3, double min_solid_fraction,
                      bfb_cellchem_temperature_t temperature, double cp_p_J_kgK) {
  if (!cc) return BFBCHEM_EARG;
  memset(cc, 0, sizeof *cc);
  if (!chem || !W_kg_mol) {
    snprintf(cc->msg, sizeof cc->msg, "cellchem_init: NULL chemistry object or molar masses");
    return BFBCHEM_EARG;
  }
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    const double M = bfbchem_molar_mass(chem, i);
    /* The two data sets use different atomic weights (~2e-5 apart); 1e-3 still tells
     * any two of the six species apart. */
    if (!(fabs(W_kg_mol[i] - M) <= 1e-3 * M)) {
      snprintf(cc->msg, sizeof cc->msg,
               "cellchem_init: molar mass of %s is %g kg/mol in the flow solver, %g kg/mol in "
               "libbfbchem: wrong species mapping or data",
               bfbchem_species_name(i), W_kg_mol[i], M);
      return BFBCHEM_EARG;
    }
    cc->W_kg_mol[i] = W_kg_mol[i];
  }
  if (!(rho_p_kg_m3 > 0.0) || !isfinite(rho_p_kg_m3)) {
    snprintf(cc->msg, sizeof cc->msg, "cellchem_init: particle density %g kg/m3 must be positive",
             rho_p_kg_m3);
    return BFBCHEM_EARG;
  }
  if (!(min_solid_fraction >= 0.0 && min_solid_fraction < 1.0)) {
    snprintf(cc->msg, sizeof cc->msg, "cellchem_init: minimum solid fraction %g must lie in [0, 1)",
             min_solid_fraction);
    return BFBCHEM_EARG;
  }
  if (temperature != BFB_CELLCHEM_FROZEN && temperature != BFB_CELLCHEM_ADIABATIC &&
      temperature != BFB_CELLCHEM_COUPLED) {
    snprintf(cc->msg, sizeof cc->msg, "cellchem_init: temperature mode %d is not frozen, adiabatic or coupled",
             (int)temperature);
    return BFBCHEM_EARG;
  }
  if (temperature == BFB_CELLCHEM_COUPLED && (!(cp_p_J_kgK > 0.0) || !isfinite(cp_p_J_kgK))) {
    snprintf(cc->msg, sizeof cc->msg, "cellchem_init: catalyst heat capacity %g J/(kg K) must be positive",
             cp_p_J_kgK);
    return BFBCHEM_EARG;
  }
  cc->chem = chem;
  cc->rho_p_kg_m3 = rho_p_kg_m3;
  cc->min_solid_fraction = min_solid_fraction;
  cc->temperature = temperature;
  cc->cp_p_J_kgK = temperature == BFB_CELLCHEM_COUPLED ? cp_p_J_kgK : 0.0;
  return BFBCHEM_SUCCESS;
}

int bfb_cellchem_normalise(const double Y[BFBCHEM_NSP], double y[BFBCHEM_NSP]) {
  double sum = 0.0;
  int clipped = 0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    if (!isfinite(Y[i])) return BFBCHEM_ECOMP;
    if (Y[i] < -BFB_CELLCHEM_CLIP_REPORT) clipped = 1;
    y[i] = Y[i] > 0.0 ? Y[i] : 0.0;
    sum += y[i];
  }
  if (!(sum > 0.0)) return BFBCHEM_ECOMP;
  for (int i = 0; i < BFBCHEM_NSP; ++i) y[i] /= sum;
  return clipped;
}

int bfb_cellchem_cell(bfb_cellchem_t *cc, double T_K, double p_Pa, const double Y[BFBCHEM_NSP],
                      double eps, double rho_kg_m3, double T_cat_K, double hA_W_m3K, double dt_s,
                      double S_kg_m3s[BFBCHEM_NSP], double R_kmol_m3s[BFBCHEM_NRX],
                      bfbchem_stats_t *st, int *clipped) {
  bfbchem_stats_t local;
  if (!st) st = &local;
  memset(st, 0, sizeof *st);
  if (clipped) *clipped = 0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) S_kg_m3s[i] = 0.0;
  for (int r = 0; r < BFBCHEM_NRX; ++r) R_kmol_m3s[r] = 0.0;
  if (!(eps > 0.0 && eps <= 1.0)) { /* also NaN */
    snprintf(cc->msg, sizeof cc->msg, "gas fraction %g outside (0, 1]", eps);
    return BFBCHEM_EARG;
  }
  /* A freeboard cell: one comparison, no call. */
  if (1.0 - eps < cc->min_solid_fraction) {
    st->skipped = 1;
    return BFBCHEM_SUCCESS;
  }
  if (!(rho_kg_m3 > 0.0) || !isfinite(rho_kg_m3) || !(dt_s > 0.0) || !isfinite(dt_s)) {
    snprintf(cc->msg, sizeof cc->msg, "gas density %g kg/m3 and time step %g s must be positive",
             rho_kg_m3, dt_s);
    return BFBCHEM_EARG;
  }
  double y[BFBCHEM_NSP];
  const int cl = bfb_cellchem_normalise(Y, y);
  if (cl < 0) {
    snprintf(cc->msg, sizeof cc->msg, "mass fractions not finite or none positive");
    return cl;
  }
  if (clipped) *clipped = cl;

  /* The composition as mole fractions: the quantity both gases agree on. */
  double N = 0.0; /* mol per kg of the solver's gas */
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += y[i] / cc->W_kg_mol[i];
  double Mb = 0.0, yb[BFBCHEM_NSP], yb1[BFBCHEM_NSP];
  for (int i = 0; i < BFBCHEM_NSP; ++i) Mb += (y[i] / cc->W_kg_mol[i] / N) * bfbchem_molar_mass(cc->chem, i);
  for (int i = 0; i < BFBCHEM_NSP; ++i)
    yb1[i] = yb[i] = (y[i] / cc->W_kg_mol[i] / N) * bfbchem_molar_mass(cc->chem, i) / Mb;

  double T = T_K;
  const double cat = cc->rho_p_kg_m3 * (1.0 - eps) / eps; /* kg_cat per m3 of gas */
  int rc;
  if (cc->temperature == BFB_CELLCHEM_COUPLED) {
    /* per m3 of gas, as cat: the catalyst's heat capacity and the particles' h A */
    double Tcat = T_cat_K;
    rc = bfbchem_cell_advance_coupled(cc->chem, &T, &Tcat, p_Pa, yb1, cat, cc->cp_p_J_kgK * cat,
                                      hA_W_m3K / eps, dt_s, st);
  } else {
    rc = bfbchem_cell_advance(cc->chem, &T, p_Pa, yb1, cat, dt_s, cc->temperature == BFB_CELLCHEM_ADIABATIC, st);
  }
  if (rc) {
    snprintf(cc->msg, sizeof cc->msg, "%s", bfbchem_last_error(cc->chem));
    return rc;
  }
  /* Extents per mole of gas: CH4 comes from R1 only, CO2 from R2 only; libbfbchem keeps
   * the mass of its 1 kg basis, so dY_k/M_k is the change of moles per kg exactly. */
  double zeta[BFBCHEM_NRX];
  zeta[BFBCHEM_R_METH] = (yb1[BFBCHEM_CH4] - yb[BFBCHEM_CH4]) / bfbchem_molar_mass(cc->chem, BFBCHEM_CH4) * Mb;
  zeta[BFBCHEM_R_WGS] = (yb1[BFBCHEM_CO2] - yb[BFBCHEM_CO2]) / bfbchem_molar_mass(cc->chem, BFBCHEM_CO2) * Mb;

  const double c = eps * rho_kg_m3 * N / dt_s; /* mol of gas per m3 (total) over dt, per s */
  for (int i = 0; i < BFBCHEM_NSP; ++i)
    S_kg_m3s[i] = c * cc->W_kg_mol[i] * (nu[i][0] * zeta[0] + nu[i][1] * zeta[1]);
  for (int r = 0; r < BFBCHEM_NRX; ++r) R_kmol_m3s[r] = 1e-3 * c * zeta[r];
  return BFBCHEM_SUCCESS;
}

int bfb_cellchem_cells(bfb_cellchem_t *cc, long n, const double *T_K, const double *p_Pa,
                       const double *Y, const double *eps, const double *rho_kg_m3,
                       const double *T_cat_K, const double *hA_W_m3K, double dt_s,
                       double *S_kg_m3s, double *R_kmol_m3s, bfb_cellchem_totals_t *tot,
                       long *failed) {
  if (cc->temperature == BFB_CELLCHEM_COUPLED && (!T_cat_K || !hA_W_m3K)) {
    snprintf(cc->msg, sizeof cc->msg, "cellchem_cells: coupled temperature without catalyst temperatures "
             "and heat transfer coefficients");
    if (failed) *failed = n > 0 ? 0 : -1;
    return BFBCHEM_EARG;
  }
  bfb_cellchem_totals_t local;
  if (!tot) tot = &local;
  memset(tot, 0, sizeof *tot);
  if (failed) *failed = -1;
  for (long k = 0; k < n; ++k) {
    bfbchem_stats_t st;
    int cl = 0;
    const int rc = bfb_cellchem_cell(cc, T_K[k], p_Pa[k], Y + BFBCHEM_NSP * k, eps[k], rho_kg_m3[k],
                                     T_cat_K ? T_cat_K[k] : T_K[k], hA_W_m3K ? hA_W_m3K[k] : 0.0, dt_s,
                                     S_kg_m3s + BFBCHEM_NSP * k, R_kmol_m3s + BFBCHEM_NRX * k, &st, &cl);
    if (rc) {
      if (failed) *failed = k;
      return rc;
    }
    if (st.skipped) continue;
    tot->cells += 1;
    tot->steps += st.steps;
    tot->rejected += st.rejected;
    tot->clipped += cl;
    if (st.element_err > tot->max_element_err) tot->max_element_err = st.element_err;
  }
  return BFBCHEM_SUCCESS;
}
