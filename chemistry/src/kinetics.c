/* Catalytic kinetics of R1 (methanation) and R2 (water-gas shift), Eqs. (16)-(23), with
 * the analytic derivatives the integrators use.
 *
 * Eq. (16): r1 = k1 K_C (p_CO p_H2^3 - p_CH4 p_H2O / K1) / (p_CO^0.5 p_H2^2.5 DEN^2)
 * Eq. (17): r2 = k2 (p_CO p_H2O - p_CO2 p_H2 / K2) / (p_H2^0.5 DEN^2)
 *           DEN = 1 + K_C p_CO^0.5 + K_OH p_H2O p_H2^-0.5
 *
 * The p -> 0 limit (NOTES.md item 6). As printed, the reverse term of Eq. (16) grows like
 * p_CH4 p_H2O / (p_CO^0.5 p_H2^2.5) and Eq. (17) like p_CO p_H2O / p_H2^0.5: both are
 * unbounded when p_CO or p_H2 -> 0 (every cell starts in argon). The treatment here:
 *   - the mass-action numerators (driving forces) are kept exactly, so r = 0 exactly at
 *     Q = K and sign(r) = sign(1 - Q/K): the rate never drives a composition past
 *     equilibrium (thermodynamic consistency);
 *   - every p_CO and p_H2 in a kinetic denominator or in DEN is replaced by
 *     q = sqrt(p^2 + p_eps^2), p_eps from the mechanism file (default 1e-4 bar).
 * q >= p_eps, so the rates are finite and bounded; q is smooth (C-infinity) in p, so the
 * rates and their Jacobian are continuous, and q = p (1 + O(p_eps^2/p^2)): at the feed
 * (p_CO = 0.2 bar) the relative change of Eq. (16) is ~1e-7, far below the kinetic data's
 * accuracy. At each face of the composition simplex the rate of every species at zero
 * amount is a production (e.g. at p_CO = 0 both numerators are <= 0, so CO is made), so
 * the exact solution stays non-negative; the integrator enforces it numerically.
 */
#include "bfbchem_internal.h"

#include <math.h>
#include <string.h>

/* X(T) = A exp[E/(R T_ref) (1 - T_ref/T)], Eqs. (18)-(23); dlnX/dT = E/(R T^2). */
static void temp_fns(const bfbchem_t *c, double T, double v[MF_N], double dln[MF_N]) {
  for (int i = 0; i < MF_N; ++i) {
    v[i] = c->A[i] * exp(c->E[i] / (BFB_R_J_MOLK * c->T_ref) * (1.0 - c->T_ref / T));
    dln[i] = c->E[i] / (BFB_R_J_MOLK * T * T);
  }
}

/* Equilibrium constants used by the driving forces: K1 [bar^-2], K2 [-]. */
static void eq_consts(const bfbchem_t *c, double T, const double v[MF_N], const double dln[MF_N],
                      double K[2], double dlnK[2]) {
  if (c->eq_from_thermo) {
    double lnK[2];
    bfb_lnK_thermo(c, T, lnK, dlnK);
    K[0] = exp(lnK[0]);
    K[1] = exp(lnK[1]);
  } else {
    K[0] = v[MF_KMETH];
    K[1] = v[MF_KWGS];
    dlnK[0] = dln[MF_KMETH];
    dlnK[1] = dln[MF_KWGS];
  }
}

void bfb_tfun(const bfbchem_t *c, double T, bfb_tfun_t *tf) {
  tf->T = T;
  temp_fns(c, T, tf->v, tf->dln);
  eq_consts(c, T, tf->v, tf->dln, tf->K, tf->dlnK);
  tf->iK[0] = 1.0 / tf->K[0];
  tf->iK[1] = 1.0 / tf->K[1];
}

void bfb_rates_kernel(const bfbchem_t *c, double T, const double pin[BFBCHEM_NSP], double r[2],
                      double rfwd[2], double drdp[2][BFBCHEM_NSP], double drdT[2]) {
  bfb_tfun_t tf;
  bfb_tfun(c, T, &tf);
  bfb_rates_tf(c, &tf, pin, r, rfwd, drdp, drdT);
}

void bfb_rates_tf(const bfbchem_t *c, const bfb_tfun_t *tf, const double pin[BFBCHEM_NSP], double r[2],
                  double rfwd[2], double drdp[2][BFBCHEM_NSP], double drdT[2]) {
  /* Written with reciprocals computed once (3 divisions per call): this kernel is the inner
   * loop of the cell integrator. q = sqrt(p^2 + p_eps^2) for CO and H2 (see the top). */
  const double *v = tf->v, *dln = tf->dln, *dlnK = tf->dlnK;
  double p[BFBCHEM_NSP];
  for (int k = 0; k < BFBCHEM_NSP; ++k) p[k] = pin[k] > 0.0 ? pin[k] : 0.0;
  const double pCO = p[BFBCHEM_CO], pH2 = p[BFBCHEM_H2], pCH4 = p[BFBCHEM_CH4];
  const double pH2O = p[BFBCHEM_H2O], pCO2 = p[BFBCHEM_CO2];
  const double e2 = c->p_eps_bar * c->p_eps_bar;
  const double qCO = sqrt(pCO * pCO + e2), qH2 = sqrt(pH2 * pH2 + e2);
  const double k1 = v[MF_kMETH], k2 = v[MF_kWGS], KC = v[MF_KC], KOH = v[MF_KOH];
  const double sqCO = sqrt(qCO), sqH2 = sqrt(qH2);
  const double iK1 = tf->iK[0], iK2 = tf->iK[1];
  const double iqC = 1.0 / qCO, iqH = 1.0 / qH2;
  const double isqCO = sqCO * iqC, isqH2 = sqH2 * iqH;         /* 1/sqrt(q) = sqrt(q)/q */
  const double DEN = 1.0 + KC * sqCO + KOH * pH2O * isqH2;
  const double iDEN = 1.0 / DEN, iDEN2 = iDEN * iDEN;
  const double N1f = pCO * pH2 * pH2 * pH2, N1r = pCH4 * pH2O * iK1;
  const double N2f = pCO * pH2O, N2r = pCO2 * pH2 * iK2;
  const double N1 = N1f - N1r, N2 = N2f - N2r;
  const double iD1 = isqCO * iqH * iqH * isqH2;                /* 1/(q_CO^0.5 q_H2^2.5) */
  const double F1 = iD1 * iDEN2, F2 = isqH2 * iDEN2;
  const double c1 = k1 * KC;
  r[0] = c1 * N1 * F1;
  r[1] = k2 * N2 * F2;
  if (rfwd) {
    rfwd[0] = c1 * N1f * F1;
    rfwd[1] = k2 * N2f * F2;
  }
  if (drdp) {
    /* dq/dp = p/q; derivatives of ln F1, ln F2 and of the numerators. */
    const double iq2CO = iqC * iqC, iq2H2 = iqH * iqH;
    const double dDEN_dCO = 0.5 * KC * isqCO * pCO * iqC;          /* K_C/(2 sqrt q) * p/q */
    const double dDEN_dH2 = -0.5 * KOH * pH2O * isqH2 * iqH * pH2 * iqH; /* -K_OH pH2O/(2 q^1.5) p/q */
    const double dDEN_dH2O = KOH * isqH2;
    double dlnF1[BFBCHEM_NSP] = {0}, dlnF2[BFBCHEM_NSP] = {0};
    dlnF1[BFBCHEM_CO] = -0.5 * pCO * iq2CO - 2.0 * dDEN_dCO * iDEN;
    dlnF1[BFBCHEM_H2] = -2.5 * pH2 * iq2H2 - 2.0 * dDEN_dH2 * iDEN;
    dlnF1[BFBCHEM_H2O] = -2.0 * dDEN_dH2O * iDEN;
    dlnF2[BFBCHEM_CO] = -2.0 * dDEN_dCO * iDEN;
    dlnF2[BFBCHEM_H2] = -0.5 * pH2 * iq2H2 - 2.0 * dDEN_dH2 * iDEN;
    dlnF2[BFBCHEM_H2O] = dlnF1[BFBCHEM_H2O];
    double dN1[BFBCHEM_NSP] = {0}, dN2[BFBCHEM_NSP] = {0};
    dN1[BFBCHEM_CO] = pH2 * pH2 * pH2;
    dN1[BFBCHEM_H2] = 3.0 * pCO * pH2 * pH2;
    dN1[BFBCHEM_CH4] = -pH2O * iK1;
    dN1[BFBCHEM_H2O] = -pCH4 * iK1;
    dN2[BFBCHEM_CO] = pH2O;
    dN2[BFBCHEM_H2O] = pCO;
    dN2[BFBCHEM_CO2] = -pH2 * iK2;
    dN2[BFBCHEM_H2] = -pCO2 * iK2;
    const double a1 = c1 * F1, a2 = k2 * F2;
    for (int k = 0; k < BFBCHEM_NSP; ++k) {
      /* a negative (clipped) input has zero derivative; at exactly 0 the derivative is the
       * one-sided one, into the simplex, where the solution goes */
      double on = pin[k] >= 0.0 ? 1.0 : 0.0;
      drdp[0][k] = on * a1 * (dN1[k] + N1 * dlnF1[k]);
      drdp[1][k] = on * a2 * (dN2[k] + N2 * dlnF2[k]);
    }
  }
  if (drdT) {
    const double dlnDEN_dT = (KC * dln[MF_KC] * sqCO + KOH * dln[MF_KOH] * pH2O * isqH2) * iDEN;
    drdT[0] = r[0] * (dln[MF_kMETH] + dln[MF_KC] - 2.0 * dlnDEN_dT) + c1 * F1 * N1r * dlnK[0];
    drdT[1] = r[1] * (dln[MF_kWGS] - 2.0 * dlnDEN_dT) + k2 * F2 * N2r * dlnK[1];
  }
}

static int check_state(bfbchem_t *c, double T, double p, const double X[BFBCHEM_NSP]) {
  if (!c || !X) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(c, T, p);
  if (rc) return rc;
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    if (!isfinite(X[k])) return bfb_fail(c, BFBCHEM_ECOMP, "mole fraction of %s is not finite", bfbchem_species_name(k));
  return BFBCHEM_SUCCESS;
}

int bfbchem_rates(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                  double r[BFBCHEM_NRX], double rfwd[BFBCHEM_NRX]) {
  int rc = check_state(chem, T_K, p_Pa, X);
  if (rc) return rc;
  if (!r) return BFBCHEM_EARG;
  double pb[BFBCHEM_NSP];
  for (int k = 0; k < BFBCHEM_NSP; ++k) pb[k] = X[k] * p_Pa / BFB_PA_PER_BAR;
  bfb_rates_kernel(chem, T_K, pb, r, rfwd, NULL, NULL);
  return BFBCHEM_SUCCESS;
}

int bfbchem_rates_jacobian(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                           double r[BFBCHEM_NRX], double drdX[BFBCHEM_NRX * BFBCHEM_NSP],
                           double drdT[BFBCHEM_NRX]) {
  int rc = check_state(chem, T_K, p_Pa, X);
  if (rc) return rc;
  if (!r || !drdX || !drdT) return BFBCHEM_EARG;
  double pb[BFBCHEM_NSP], dp[2][BFBCHEM_NSP];
  const double P = p_Pa / BFB_PA_PER_BAR;
  for (int k = 0; k < BFBCHEM_NSP; ++k) pb[k] = X[k] * P;
  bfb_rates_kernel(chem, T_K, pb, r, NULL, dp, drdT);
  for (int j = 0; j < BFBCHEM_NRX; ++j)
    for (int k = 0; k < BFBCHEM_NSP; ++k) drdX[j * BFBCHEM_NSP + k] = dp[j][k] * P;
  return BFBCHEM_SUCCESS;
}

int bfbchem_source(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                   double w[BFBCHEM_NSP], double dwdX[BFBCHEM_NSP * BFBCHEM_NSP],
                   double dwdT[BFBCHEM_NSP]) {
  if (!w) return BFBCHEM_EARG;
  double r[2], drdX[2 * BFBCHEM_NSP], drdT[2];
  int rc = bfbchem_rates_jacobian(chem, T_K, p_Pa, X, r, drdX, drdT);
  if (rc) return rc;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    w[i] = bfb_nu[i][0] * r[0] + bfb_nu[i][1] * r[1];
    if (dwdT) dwdT[i] = bfb_nu[i][0] * drdT[0] + bfb_nu[i][1] * drdT[1];
    if (dwdX)
      for (int k = 0; k < BFBCHEM_NSP; ++k)
        dwdX[i * BFBCHEM_NSP + k] = bfb_nu[i][0] * drdX[k] + bfb_nu[i][1] * drdX[BFBCHEM_NSP + k];
  }
  return BFBCHEM_SUCCESS;
}

int bfbchem_Keq(bfbchem_t *chem, double T_K, double K_mech[BFBCHEM_NRX], double K_thermo[BFBCHEM_NRX]) {
  if (!chem) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(chem, T_K, BFB_PATM_PA);
  if (rc) return rc;
  double v[MF_N], dln[MF_N];
  temp_fns(chem, T_K, v, dln);
  if (K_mech) {
    K_mech[0] = v[MF_KMETH];
    K_mech[1] = v[MF_KWGS];
  }
  if (K_thermo) {
    double lnK[2];
    bfb_lnK_thermo(chem, T_K, lnK, NULL);
    K_thermo[0] = exp(lnK[0]);
    K_thermo[1] = exp(lnK[1]);
  }
  return BFBCHEM_SUCCESS;
}
