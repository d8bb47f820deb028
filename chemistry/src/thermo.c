/* Thermodynamic and transport properties of the ideal-gas mixture.
 *
 * Thermo: NASA 7-coefficient polynomials (GRI-Mech 3.0, 1 atm standard state):
 *   cp/R = a1 + a2 T + a3 T^2 + a4 T^3 + a5 T^4,  h/(RT) = a1 + a2 T/2 + ... + a6/T,
 *   s/R  = a1 ln T + a2 T + a3 T^2/2 + a4 T^3/3 + a5 T^4/4 + a7.
 * Transport (Hirschfelder, Curtiss & Bird 1954; Kee et al., CHEMKIN transport manual):
 *   viscosity  mu_k = (5/16) sqrt(pi m_k kB T) / (pi sigma_k^2 Omega22*), Chapman-Enskog;
 *   Omega22*, Omega11* for non-polar molecules from Neufeld, Janzen & Aziz (1972);
 *   for polar molecules (H2O) Omega22* from the Stockmayer tables of Monchick & Mason
 *   (1961), Omega11* with Brokaw's (1969) 0.19 delta*^2/T* correction;
 *   mixture viscosity by the rigorous first-order Chapman-Enskog formula (Hirschfelder,
 *   Curtiss & Bird 1954, Eq. 8.2-22) -- Wilke's (1950) rule is also reported; for the
 *   H2-rich feed it is 6.6% above the rigorous value (and above the Herning-Zipperer
 *   estimate from measured pure-gas data), beyond the 5% the bed model needs; conductivity by the modified Eucken correlation
 *   (Poling, Prausnitz & O'Connell 2001, Eq. 10-3.3) mixed with the Mason-Saxena form of
 *   Wassiljewa's equation; binary diffusion by Chapman-Enskog, mixture-averaged
 *   D_k = (1 - Y_k) / sum_{j != k} X_j / D_jk (Bird, Stewart & Lightfoot).
 */
#include "bfbchem_internal.h"

#include <math.h>
#include <string.h>

void bfb_nasa(const bfbchem_t *c, int k, double T, double *cp_R, double *h_RT, double *s_R,
              double *dcpR_dT) {
  const double *a = c->nasa[k][T < c->T_mid[k] ? 0 : 1];
  if (cp_R) *cp_R = a[0] + T * (a[1] + T * (a[2] + T * (a[3] + T * a[4])));
  if (h_RT) *h_RT = a[0] + T * (a[1] / 2 + T * (a[2] / 3 + T * (a[3] / 4 + T * a[4] / 5))) + a[5] / T;
  if (s_R) *s_R = a[0] * log(T) + T * (a[1] + T * (a[2] / 2 + T * (a[3] / 3 + T * a[4] / 4))) + a[6];
  if (dcpR_dT) *dcpR_dT = a[1] + T * (2 * a[2] + T * (3 * a[3] + T * 4 * a[4]));
}

void bfb_lnK_thermo(const bfbchem_t *c, double T, double lnK[2], double dlnK_dT[2]) {
  double g[BFBCHEM_NSP], h[BFBCHEM_NSP];
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    double hRT, sR;
    bfb_nasa(c, k, T, NULL, &hRT, &sR, NULL);
    g[k] = hRT - sR;
    h[k] = hRT;
  }
  for (int r = 0; r < BFBCHEM_NRX; ++r) {
    double dg = 0.0, dh = 0.0;
    for (int k = 0; k < BFBCHEM_NSP; ++k) {
      dg += bfb_nu[k][r] * g[k];
      dh += bfb_nu[k][r] * h[k];
    }
    /* K0 refers to p0 = 1 atm; in bar: K_p = K0 (p0 / 1 bar)^(sum nu). */
    lnK[r] = -dg + bfb_dnu[r] * log(BFB_PATM_PA / BFB_PA_PER_BAR);
    if (dlnK_dT) dlnK_dT[r] = dh / T; /* van 't Hoff: dH/(R T^2) = (dH/RT)/T */
  }
}

int bfbchem_species_thermo(bfbchem_t *chem, int k, double T_K, double *cp_J_molK,
                           double *h_J_mol, double *s_J_molK) {
  if (!chem || k < 0 || k >= BFBCHEM_NSP) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(chem, T_K, BFB_PATM_PA);
  if (rc) return rc;
  double cp, h, s;
  bfb_nasa(chem, k, T_K, &cp, &h, &s, NULL);
  if (cp_J_molK) *cp_J_molK = cp * BFB_R_J_MOLK;
  if (h_J_mol) *h_J_mol = h * BFB_R_J_MOLK * T_K;
  if (s_J_molK) *s_J_molK = s * BFB_R_J_MOLK;
  return BFBCHEM_SUCCESS;
}

int bfbchem_reaction_enthalpy(bfbchem_t *chem, double T_K, double dH_J_mol[BFBCHEM_NRX]) {
  if (!chem || !dH_J_mol) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(chem, T_K, BFB_PATM_PA);
  if (rc) return rc;
  for (int r = 0; r < BFBCHEM_NRX; ++r) dH_J_mol[r] = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    double h;
    bfb_nasa(chem, k, T_K, NULL, &h, NULL, NULL);
    for (int r = 0; r < BFBCHEM_NRX; ++r) dH_J_mol[r] += bfb_nu[k][r] * h * BFB_R_J_MOLK * T_K;
  }
  return BFBCHEM_SUCCESS;
}

/* ---- collision integrals ------------------------------------------------ */

/* Neufeld, Janzen & Aziz, J. Chem. Phys. 57 (1972) 1100: Lennard-Jones (12-6) fits. */
static double omega22_lj(double Ts) {
  return 1.16145 * pow(Ts, -0.14874) + 0.52487 * exp(-0.77320 * Ts) + 2.16178 * exp(-2.43787 * Ts);
}
static double omega11_lj(double Ts) {
  return 1.06036 * pow(Ts, -0.15610) + 0.19300 * exp(-0.47635 * Ts) + 1.03587 * exp(-1.52996 * Ts) +
         1.76474 * exp(-3.89411 * Ts);
}

/* Monchick & Mason, J. Chem. Phys. 35 (1961) 1676, Table: Omega(2,2)* of the Stockmayer
 * potential versus T* (rows) and delta* (columns 0, .25, .5, .75, 1, 1.5, 2, 2.5). Only the
 * T* rows 0.3 .. 10 are kept: H2O (eps/k = 572.4 K) has T* = 0.52 .. 6.1 over 300-3500 K. */
static const double mm_tstar[] = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.6, 1.8,
                                  2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0};
static const double mm_delta[8] = {0.0, 0.25, 0.50, 0.75, 1.0, 1.5, 2.0, 2.5};
static const double mm_om22[][8] = {
    {2.8399, 2.836, 2.936, 3.168, 3.511, 4.329, 5.126, 5.874},
    {2.5310, 2.522, 2.586, 2.749, 3.004, 3.640, 4.282, 4.895},
    {2.2837, 2.277, 2.329, 2.460, 2.665, 3.187, 3.727, 4.249},
    {2.0838, 2.081, 2.130, 2.243, 2.417, 2.862, 3.329, 3.786},
    {1.9220, 1.924, 1.970, 2.072, 2.225, 2.614, 3.028, 3.435},
    {1.7902, 1.795, 1.840, 1.934, 2.070, 2.417, 2.788, 3.156},
    {1.6823, 1.689, 1.733, 1.820, 1.944, 2.258, 2.596, 2.933},
    {1.5929, 1.601, 1.644, 1.725, 1.838, 2.124, 2.435, 2.746},
    {1.4551, 1.465, 1.504, 1.574, 1.670, 1.913, 2.181, 2.451},
    {1.3551, 1.365, 1.400, 1.461, 1.544, 1.754, 1.989, 2.228},
    {1.2800, 1.289, 1.321, 1.374, 1.447, 1.630, 1.838, 2.053},
    {1.2219, 1.231, 1.259, 1.306, 1.370, 1.532, 1.718, 1.912},
    {1.1757, 1.184, 1.209, 1.251, 1.307, 1.451, 1.618, 1.795},
    {1.0933, 1.100, 1.119, 1.150, 1.193, 1.304, 1.435, 1.578},
    {1.0388, 1.044, 1.059, 1.083, 1.117, 1.204, 1.310, 1.428},
    {0.99963, 1.004, 1.016, 1.035, 1.062, 1.133, 1.220, 1.319},
    {0.96988, 0.9732, 0.983, 0.9991, 1.021, 1.079, 1.153, 1.236},
    {0.92676, 0.9291, 0.936, 0.9473, 0.9628, 1.005, 1.058, 1.121},
    {0.89616, 0.8979, 0.903, 0.9114, 0.923, 0.9545, 0.9955, 1.044},
    {0.87272, 0.8741, 0.878, 0.8845, 0.8935, 0.9181, 0.9505, 0.9893},
    {0.85379, 0.8549, 0.858, 0.8632, 0.8703, 0.8901, 0.9164, 0.9482},
    {0.83795, 0.8388, 0.8414, 0.8456, 0.8515, 0.8678, 0.8895, 0.916},
    {0.82435, 0.8251, 0.8273, 0.8308, 0.8356, 0.8493, 0.8676, 0.8901},
};
#define MM_NT ((int)(sizeof mm_tstar / sizeof mm_tstar[0]))

/* Three-point Lagrange interpolation through (x[i], y[i]), i = 0..2. */
static double lagr3(const double *x, const double *y, double x0) {
  double l0 = (x0 - x[1]) * (x0 - x[2]) / ((x[0] - x[1]) * (x[0] - x[2]));
  double l1 = (x0 - x[0]) * (x0 - x[2]) / ((x[1] - x[0]) * (x[1] - x[2]));
  double l2 = (x0 - x[0]) * (x0 - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
  return l0 * y[0] + l1 * y[1] + l2 * y[2];
}

/* Omega22* of the Stockmayer potential: quadratic in delta* across three columns and
 * quadratic in ln T* across three rows (the interpolation CHEMKIN and Cantera use). */
static double omega22_mm(double Ts, double ds) {
  if (Ts < mm_tstar[0]) Ts = mm_tstar[0];
  if (Ts > mm_tstar[MM_NT - 1]) Ts = mm_tstar[MM_NT - 1];
  if (ds > 2.5) ds = 2.5;
  int i = 1;
  while (i < MM_NT - 2 && mm_tstar[i] < Ts) ++i;
  int i0 = i - 1; /* rows i0 .. i0+2 */
  int jd = 1;
  while (jd < 6 && mm_delta[jd] < ds) ++jd;
  int j0 = jd - 1;
  double lt[3], v[3];
  for (int r = 0; r < 3; ++r) {
    double yy[3] = {mm_om22[i0 + r][j0], mm_om22[i0 + r][j0 + 1], mm_om22[i0 + r][j0 + 2]};
    v[r] = lagr3(&mm_delta[j0], yy, ds);
    lt[r] = log(mm_tstar[i0 + r]);
  }
  return lagr3(lt, v, log(Ts));
}

/* Reduced dipole moment delta* = mu^2 / (2 eps sigma^3) (Gaussian units: mu in statC cm). */
static double delta_star(double mu_D, double eps_k, double sigma_A) {
  double mu = mu_D * 1e-18;               /* statC cm */
  double eps = eps_k * BFB_KB_J_K * 1e7;  /* erg */
  double sig = sigma_A * 1e-8;            /* cm */
  return 0.5 * mu * mu / (eps * sig * sig * sig);
}

static double species_mu(const bfbchem_t *c, int k, double T) {
  double Ts = T / c->eps_k[k];
  double om = (c->dipole_D[k] > 0.0) ? omega22_mm(Ts, delta_star(c->dipole_D[k], c->eps_k[k], c->sigma_A[k]))
                                     : omega22_lj(Ts);
  double m = c->M[k] / BFB_NA_1_MOL; /* kg per molecule */
  double sig = c->sigma_A[k] * 1e-10;
  return 5.0 / 16.0 * sqrt(M_PI * m * BFB_KB_J_K * T) / (M_PI * sig * sig * om);
}

/* Modified Eucken: lambda = mu/M (1.32 Cv + 1.77 R), Cv = Cp - R molar; monatomic gases get
 * the exact Eucken value 15/4 R mu/M (the modified form gives the same for Cv = 3R/2). */
static double species_lambda(const bfbchem_t *c, int k, double T, double mu) {
  double cpR;
  bfb_nasa(c, k, T, &cpR, NULL, NULL, NULL);
  double cvR = cpR - 1.0;
  return mu / c->M[k] * BFB_R_J_MOLK * (1.32 * cvR + 1.77);
}

void bfb_transport_prepare(bfbchem_t *c) {
  for (int i = 0; i < BFBCHEM_NSP; ++i)
    for (int j = 0; j < BFBCHEM_NSP; ++j) {
      c->wilke_m25[i][j] = pow(c->M[j] / c->M[i], 0.25);
      c->wilke_root[i][j] = sqrt(8.0 * (1.0 + c->M[i] / c->M[j]));
    }
}

static double binary_D(const bfbchem_t *c, int j, int k, double T, double p) {
  double eps = sqrt(c->eps_k[j] * c->eps_k[k]);
  double sig = 0.5 * (c->sigma_A[j] + c->sigma_A[k]);
  double Ts = T / eps;
  double om = omega11_lj(Ts);
  if (c->dipole_D[j] > 0.0 && c->dipole_D[k] > 0.0) { /* polar-polar pair: Brokaw (1969) */
    double d = 0.5 * c->dipole_D[j] * 1e-18 * c->dipole_D[k] * 1e-18 /
               (eps * BFB_KB_J_K * 1e7 * pow(sig * 1e-8, 3));
    om += 0.19 * d * d / Ts;
  }
  double mj = c->M[j] / BFB_NA_1_MOL, mk = c->M[k] / BFB_NA_1_MOL;
  double mred = mj * mk / (mj + mk);
  double s = sig * 1e-10;
  double kT = BFB_KB_J_K * T;
  return 3.0 / 16.0 * sqrt(2.0 * M_PI * kT * kT * kT / mred) / (p * M_PI * s * s * om);
}

/* Rigorous first-order Chapman-Enskog mixture viscosity (Hirschfelder, Curtiss & Bird,
 * "Molecular Theory of Gases and Liquids", 1954, Eq. 8.2-22): mu = x^T H^-1 x with
 *   H_ii = x_i^2/mu_i + sum_{k!=i} 2 x_i x_k / mu_ik * M_i M_k / (M_i + M_k)^2 * (5/(3 A*_ik) + M_k/M_i)
 *   H_ik = -2 x_i x_k / mu_ik * M_i M_k / (M_i + M_k)^2 * (5/(3 A*_ik) - 1)
 * mu_ik the binary interaction viscosity (reduced mass 2 m_i m_k/(m_i + m_k) in the pure
 * formula), A*_ik = Omega22* over Omega11* of the pair. Only species present enter H. */
static double mix_mu_ce(const bfbchem_t *c, double T, const double x[BFBCHEM_NSP], const double mu[BFBCHEM_NSP]) {
  int idx[BFBCHEM_NSP], n = 0;
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    if (x[k] > 0.0) idx[n++] = k;
  /* The pair's Omega22* and Omega11* (the pow and exp) are symmetric to the bit (T* from
   * sqrt(eps_i eps_k), one product): each pair once.  mu_ik is not (its product of three
   * factors is rounded in the order written) and is evaluated for each order. */
  double o22p[BFBCHEM_NSP][BFBCHEM_NSP], o11p[BFBCHEM_NSP][BFBCHEM_NSP], mup[BFBCHEM_NSP][BFBCHEM_NSP];
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < a; ++b) {
      int i = idx[a], k = idx[b];
      double eps = sqrt(c->eps_k[i] * c->eps_k[k]), Ts = T / eps;
      double s = 0.5 * (c->sigma_A[i] + c->sigma_A[k]) * 1e-10;
      double o22 = omega22_lj(Ts), o11 = omega11_lj(Ts);
      double mi = c->M[i] / BFB_NA_1_MOL, mk = c->M[k] / BFB_NA_1_MOL;
      o22p[i][k] = o22p[k][i] = o22;
      o11p[i][k] = o11p[k][i] = o11;
      mup[i][k] = 5.0 / 16.0 * sqrt(M_PI * 2.0 * mi * mk / (mi + mk) * BFB_KB_J_K * T) / (M_PI * s * s * o22);
      mup[k][i] = 5.0 / 16.0 * sqrt(M_PI * 2.0 * mk * mi / (mk + mi) * BFB_KB_J_K * T) / (M_PI * s * s * o22);
    }
  double H[BFBCHEM_NSP][BFBCHEM_NSP + 1];
  for (int a = 0; a < n; ++a) {
    int i = idx[a];
    for (int b = 0; b <= n; ++b) H[a][b] = 0.0;
    H[a][a] = x[i] * x[i] / mu[i];
    H[a][n] = x[i];
    for (int b = 0; b < n; ++b) {
      int k = idx[b];
      if (k == i) continue;
      double o22 = o22p[i][k], o11 = o11p[i][k], muik = mup[i][k];
      double f = 2.0 * x[i] * x[k] / muik * c->M[i] * c->M[k] / ((c->M[i] + c->M[k]) * (c->M[i] + c->M[k]));
      double As = o22 / o11;
      H[a][a] += f * (5.0 / (3.0 * As) + c->M[k] / c->M[i]);
      H[a][b] = -f * (5.0 / (3.0 * As) - 1.0);
    }
  }
  /* H is symmetric positive definite: elimination without pivoting */
  for (int q = 0; q < n; ++q)
    for (int a = q + 1; a < n; ++a) {
      double l = H[a][q] / H[q][q];
      for (int b = q; b <= n; ++b) H[a][b] -= l * H[q][b];
    }
  double y[BFBCHEM_NSP], m = 0.0;
  for (int a = n - 1; a >= 0; --a) {
    y[a] = H[a][n];
    for (int b = a + 1; b < n; ++b) y[a] -= H[a][b] * y[b];
    y[a] /= H[a][a];
    m += x[idx[a]] * y[a];
  }
  return m;
}

int bfbchem_species_transport(bfbchem_t *chem, int k, double T_K, double *mu_Pa_s,
                              double *lambda_W_mK) {
  if (!chem || k < 0 || k >= BFBCHEM_NSP) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(chem, T_K, BFB_PATM_PA);
  if (rc) return rc;
  double mu = species_mu(chem, k, T_K);
  if (mu_Pa_s) *mu_Pa_s = mu;
  if (lambda_W_mK) *lambda_W_mK = species_lambda(chem, k, T_K, mu);
  return BFBCHEM_SUCCESS;
}

int bfbchem_binary_diffusion(bfbchem_t *chem, int j, int k, double T_K, double p_Pa,
                             double *D_m2_s) {
  if (!chem || !D_m2_s || j < 0 || k < 0 || j >= BFBCHEM_NSP || k >= BFBCHEM_NSP) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(chem, T_K, p_Pa);
  if (rc) return rc;
  *D_m2_s = binary_D(chem, j, k, T_K, p_Pa);
  return BFBCHEM_SUCCESS;
}

int bfbchem_mixture_props(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                          bfbchem_props_t *pr) {
  if (!chem || !pr) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(chem, T_K, p_Pa);
  if (rc) return rc;
  if ((rc = bfbchem_check_fractions(chem, X))) return rc;
  double x[BFBCHEM_NSP], sum = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) sum += X[k];
  for (int k = 0; k < BFBCHEM_NSP; ++k) x[k] = X[k] / sum;
  double M = 0.0, cp = 0.0, h = 0.0, hs = 0.0, s = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    double cpR, hRT, sR, h298;
    bfb_nasa(chem, k, T_K, &cpR, &hRT, &sR, NULL);
    bfb_nasa(chem, k, 298.15, NULL, &h298, NULL, NULL);
    M += x[k] * chem->M[k];
    cp += x[k] * cpR * BFB_R_J_MOLK;
    h += x[k] * hRT * BFB_R_J_MOLK * T_K;
    hs += x[k] * (hRT * T_K - h298 * 298.15) * BFB_R_J_MOLK;
    /* ideal mixing at p: s_k = s0_k - R ln(x_k p / p0); x ln x -> 0 as x -> 0 */
    s += x[k] * (sR - log(p_Pa / BFB_PATM_PA)) * BFB_R_J_MOLK;
    if (x[k] > 0.0) s -= x[k] * log(x[k]) * BFB_R_J_MOLK;
  }
  pr->M_kg_mol = M;
  pr->rho_kg_m3 = p_Pa * M / (BFB_R_J_MOLK * T_K);
  pr->cp_J_kgK = cp / M;
  pr->h_J_kg = h / M;
  pr->hs_J_kg = hs / M;
  pr->s_J_kgK = s / M;
  pr->g_J_kg = pr->h_J_kg - T_K * pr->s_J_kgK;
  double mu[BFBCHEM_NSP], lam[BFBCHEM_NSP];
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    mu[k] = species_mu(chem, k, T_K);
    lam[k] = species_lambda(chem, k, T_K, mu[k]);
  }
  /* Wilke: mu = sum x_i mu_i / sum_j x_j Phi_ij (Mason-Saxena uses the same Phi for lambda). */
  double mumix = 0.0, lmix = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    if (x[i] <= 0.0) continue;
    double den = 0.0;
    for (int j = 0; j < BFBCHEM_NSP; ++j) {
      double a = 1.0 + sqrt(mu[i] / mu[j]) * chem->wilke_m25[i][j];
      den += x[j] * a * a / chem->wilke_root[i][j];
    }
    mumix += x[i] * mu[i] / den;
    lmix += x[i] * lam[i] / den;
  }
  pr->mu_wilke_Pa_s = mumix;
  pr->mu_Pa_s = mix_mu_ce(chem, T_K, x, mu);
  pr->lambda_W_mK = lmix;
  /* Mixture-averaged diffusion. Mole fractions are floored at 1e-12 so that the limit of a
   * pure gas (trace diffusion of k into it) stays finite. */
  double xf[BFBCHEM_NSP], sf = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) sf += (xf[k] = x[k] > 1e-12 ? x[k] : 1e-12);
  double Mf = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) Mf += (xf[k] /= sf) * chem->M[k];
  /* D_jk = D_kj: each pair once (binary_D is symmetric to the bit for a pair that is not
   * polar-polar; such a pair is evaluated both ways, as before). */
  double Dpair[BFBCHEM_NSP][BFBCHEM_NSP];
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    for (int j = 0; j < k; ++j) {
      Dpair[j][k] = binary_D(chem, j, k, T_K, p_Pa);
      Dpair[k][j] = chem->dipole_D[j] > 0.0 && chem->dipole_D[k] > 0.0 ? binary_D(chem, k, j, T_K, p_Pa)
                                                                      : Dpair[j][k];
    }
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    double den = 0.0;
    for (int j = 0; j < BFBCHEM_NSP; ++j)
      if (j != k) den += xf[j] / Dpair[j][k];
    double Yk = xf[k] * chem->M[k] / Mf;
    pr->D_m2_s[k] = (1.0 - Yk) / den;
  }
  return BFBCHEM_SUCCESS;
}
