/* The temperature the rates see inside one CFD step of a dense bed cell.
 *
 * Reference: a 0-D bed cell (gas fraction 0.45, the paper's feed CO:H2:Ar = 0.2:0.6:0.2 at
 * 673 K and 1 atm, catalyst 1680 kg/m3 with c_p 1000 J/(kg K), d_p 0.125 mm) whose gas and
 * catalyst are integrated together, coupled by the cell's n_p h A with h from Ranz-Marshall
 * at the gas's interstitial velocity U_g/eps relative to resting particles (U_g 0.165 m/s),
 * over the quick (2e-5 s) and the full (1e-5 s) variant's CFD step.  The reference ODE is
 * written here independently of the library's integrator (only its rates, reaction
 * enthalpies, species heat capacities and transport are used), per kg of gas:
 *     dxi_j/dt = sigma r_j,   C_g dT/dt = -sum_j dH_j dxi_j/dt - G (T - T_c),
 *     C_c dT_c/dt = G (T - T_c),
 * and solved by classic RK4 with 2e4 steps per CFD step (h/tau < 1e-3 for the ~2 us thermal
 * relaxation of the gas).
 *
 * Checks: bfbchem_cell_advance_coupled gives the step-mean rates (the extents / dt) and the
 * composition change within 0.1% of the reference, the gas and catalyst temperatures within
 * 1e-3 K, and conserves gas + catalyst energy; for the record, the adiabatic-gas and the
 * frozen-temperature integrations are printed against the same reference (they miss it by
 * percents: the gas alone heats by several K within the step, a frozen T misses the
 * transient towards the quasi-steady excess). */
#include "check.h"

#include <string.h>

#define PI 3.14159265358979323846
#define NSP BFBCHEM_NSP

static const double nu[NSP][2] = {{-1, -1}, {-3, 1}, {1, 0}, {1, -1}, {0, 1}, {0, 0}};

static long ref_failures = 0; /* library calls of the reference that failed */

typedef struct {
  bfbchem_t *c;
  double n0[NSP]; /* mol per kg gas */
  double p_Pa, sigma, G, Cc; /* kg_cat, W/K, J/K per kg gas */
} ref_t;

/* y = (xi1, xi2, T, Tc) */
static void ref_rhs(const ref_t *r, const double y[4], double f[4]) {
  double n[NSP], N = 0.0, X[NSP], rate[2], dH[2], Cg = 0.0;
  for (int i = 0; i < NSP; ++i) {
    n[i] = r->n0[i] + nu[i][0] * y[0] + nu[i][1] * y[1];
    N += n[i];
  }
  for (int i = 0; i < NSP; ++i) X[i] = n[i] / N;
  int rc = bfbchem_rates(r->c, y[2], r->p_Pa, X, rate, NULL);
  rc |= bfbchem_reaction_enthalpy(r->c, y[2], dH);
  for (int i = 0; i < NSP; ++i) {
    double cp;
    rc |= bfbchem_species_thermo(r->c, i, y[2], &cp, NULL, NULL);
    Cg += n[i] * cp;
  }
  if (rc) ref_failures++;
  const double Q = r->G * (y[2] - y[3]);
  f[0] = r->sigma * rate[0];
  f[1] = r->sigma * rate[1];
  f[2] = -(dH[0] * f[0] + dH[1] * f[1] + Q) / Cg;
  f[3] = r->Cc > 0.0 ? Q / r->Cc : 0.0;
}

static void ref_integrate(const ref_t *r, double y[4], double t, int steps) {
  const double h = t / steps;
  for (int k = 0; k < steps; ++k) {
    double k1[4], k2[4], k3[4], k4[4], z[4];
    ref_rhs(r, y, k1);
    for (int i = 0; i < 4; ++i) z[i] = y[i] + 0.5 * h * k1[i];
    ref_rhs(r, z, k2);
    for (int i = 0; i < 4; ++i) z[i] = y[i] + 0.5 * h * k2[i];
    ref_rhs(r, z, k3);
    for (int i = 0; i < 4; ++i) z[i] = y[i] + h * k3[i];
    ref_rhs(r, z, k4);
    for (int i = 0; i < 4; ++i) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

int main(void) {
  bfbchem_t *c = test_create();
  CHECK_RC(bfbchem_set_tolerances(c, 1e-8, 1e-14));
  const double T0 = 673.0, P = 101325.0, eps = 0.45, rho_p = 1680.0, cp_p = 1000.0;
  const double d_p = 1.25e-4, U_g = 0.165;
  const double Xfeed[NSP] = {0.2, 0.6, 0, 0, 0, 0.2};
  double Y0[NSP];
  CHECK_RC(bfbchem_X_to_Y(c, Xfeed, Y0));
  bfbchem_props_t g;
  CHECK_RC(bfbchem_mixture_props(c, T0, P, Xfeed, &g));

  /* The cell's catalyst per m3 of gas: mass, heat capacity and n_p h A (Ranz-Marshall,
   * Re_p = eps rho |u - v| d/mu at |u - v| = U_g/eps, h = Nu kappa/d, A = pi d^2). */
  const double cat = rho_p * (1 - eps) / eps;           /* kg/m3 gas */
  const double Ccat = cat * cp_p;                       /* J/(m3 K) */
  const double Re = eps * g.rho_kg_m3 * (U_g / eps) * d_p / g.mu_Pa_s;
  const double Pr = g.mu_Pa_s * g.cp_J_kgK / g.lambda_W_mK;
  const double Nu = 2.0 + 0.6 * sqrt(Re) * cbrt(Pr);
  const double n_p = 6.0 * (1 - eps) / (PI * d_p * d_p * d_p) / eps; /* per m3 gas */
  const double G = n_p * Nu * g.lambda_W_mK / d_p * PI * d_p * d_p;  /* W/(m3 K) */
  const double tau = g.rho_kg_m3 * g.cp_J_kgK / G;
  printf("dense cell: eps %.2f, catalyst %.0f kg/m3 gas, C_cat/C_gas %.0f, Re_p %.3f, Nu %.3f, "
         "gas relaxation time %.2f us\n",
         eps, cat, Ccat / (g.rho_kg_m3 * g.cp_J_kgK), Re, Nu, 1e6 * tau);

  const double steps_s[2] = {2e-5, 1e-5};
  const char *variant[2] = {"quick", "full"};
  for (int v = 0; v < 2; ++v) {
    const double dt = steps_s[v];
    ref_t r = {c, {0}, P, cat / g.rho_kg_m3, G / g.rho_kg_m3, Ccat / g.rho_kg_m3};
    double M[NSP];
    for (int i = 0; i < NSP; ++i) M[i] = bfbchem_molar_mass(c, i);
    for (int i = 0; i < NSP; ++i) r.n0[i] = Y0[i] / M[i];
    double yr[4] = {0, 0, T0, T0};
    ref_integrate(&r, yr, dt, 20000);
    CHECK(ref_failures == 0, "reference: %ld library calls failed", ref_failures);
    double nref[NSP], mref = 0.0, Yref[NSP];
    for (int i = 0; i < NSP; ++i) mref += (nref[i] = r.n0[i] + nu[i][0] * yr[0] + nu[i][1] * yr[1]) * M[i];
    for (int i = 0; i < NSP; ++i) Yref[i] = nref[i] * M[i] / mref;

    /* the three forms of the cell integration, and the coupled one with CVODE */
    for (int form = 0; form < 4; ++form) {
      if (form == 3 && !bfbchem_cvode_available()) break;
      CHECK_RC(bfbchem_set_backend(c, form == 3 ? BFBCHEM_CVODE : BFBCHEM_ROSENBROCK));
      double Y[NSP], T = T0, Tc = T0;
      memcpy(Y, Y0, sizeof Y);
      if (form == 0 || form == 3) CHECK_RC(bfbchem_cell_advance_coupled(c, &T, &Tc, P, Y, cat, Ccat, G, dt, NULL));
      else CHECK_RC(bfbchem_cell_advance(c, &T, P, Y, cat, dt, form == 1, NULL));
      /* extents per kg of gas from CH4 (R1 only) and CO2 (R2 only) */
      const double xi1 = Y[BFBCHEM_CH4] / M[BFBCHEM_CH4], xi2 = Y[BFBCHEM_CO2] / M[BFBCHEM_CO2];
      const double e1 = xi1 / yr[0] - 1, e2 = xi2 / yr[1] - 1;
      double eY = 0.0;
      for (int i = 0; i < NSP; ++i) {
        const double dref = Yref[i] - Y0[i];
        if (fabs(dref) > 1e-3 * fabs(Yref[BFBCHEM_CH4] - Y0[BFBCHEM_CH4]))
          eY = fmax(eY, fabs((Y[i] - Y0[i]) / dref - 1));
      }
      static const char *name[4] = {"gas + catalyst (coupled)", "adiabatic gas alone     ",
                                    "frozen temperature      ", "coupled, CVODE backend  "};
      printf("%-5s step %.0e s, %s: R1 %+.4f%%, R2 %+.4f%%, max dY %.4f%%, T_gas %.4f K (ref %.4f), "
             "T_cat %.6f K (ref %.6f)\n",
             variant[v], dt, name[form], 100 * e1, 100 * e2, 100 * eY, T, yr[2], Tc, yr[3]);
      if (form == 0 || form == 3) {
        CHECK(fabs(e1) < 1e-3 && fabs(e2) < 1e-3, "%s: step-mean rates within 0.1%%: %g %g", variant[v], e1, e2);
        CHECK(eY < 1e-3, "%s: composition change within 0.1%%: %g", variant[v], eY);
        CHECK(fabs(T - yr[2]) < 1e-3 && fabs(Tc - yr[3]) < 1e-3, "%s: temperatures %g %g vs %g %g",
              variant[v], T, Tc, yr[2], yr[3]);
        /* gas enthalpy + catalyst heat conserved (per m3 of gas at the start) */
        double X1[NSP];
        bfbchem_props_t g0, g1;
        CHECK_RC(bfbchem_Y_to_X(c, Y, X1));
        CHECK_RC(bfbchem_mixture_props(c, T0, P, Xfeed, &g0));
        CHECK_RC(bfbchem_mixture_props(c, T, P, X1, &g1));
        const double dE = g.rho_kg_m3 * (g1.h_J_kg - g0.h_J_kg) + Ccat * (Tc - T0);
        CHECK(fabs(dE) < 1e-9 * Ccat * fabs(Tc - T0) + 1e-9, "%s: energy change %g J/m3", variant[v], dE);
      } else if (form == 1) {
        /* the adiabatic gas alone is what the coupled form corrects: far outside 0.1% */
        CHECK(e1 > 5e-3, "%s: the adiabatic gas alone overestimates R1 (%g)", variant[v], e1);
      }
    }
  }

  CHECK_RC(bfbchem_set_backend(c, BFBCHEM_ROSENBROCK));
  /* Limits: no conductance is the adiabatic gas; bad arguments are refused. */
  {
    double Ya[NSP], Yb[NSP], Ta = T0, Tb = T0, Tc = 650.0;
    memcpy(Ya, Y0, sizeof Ya);
    memcpy(Yb, Y0, sizeof Yb);
    CHECK_RC(bfbchem_cell_advance_coupled(c, &Ta, &Tc, P, Ya, cat, Ccat, 0.0, 1e-5, NULL));
    CHECK_RC(bfbchem_cell_advance(c, &Tb, P, Yb, cat, 1e-5, 1, NULL));
    CHECK(Ta == Tb && Tc == 650.0 && memcmp(Ya, Yb, sizeof Ya) == 0, "G = 0 is the adiabatic gas");
    CHECK(bfbchem_cell_advance_coupled(c, &Ta, &Tc, P, Ya, cat, 0.0, G, 1e-5, NULL) == BFBCHEM_EARG,
          "conductance without heat capacity");
    CHECK(bfbchem_cell_advance_coupled(c, &Ta, &Tc, P, Ya, cat, Ccat, -1.0, 1e-5, NULL) == BFBCHEM_EARG,
          "negative conductance");
    CHECK(bfbchem_cell_advance_coupled(c, &Ta, &Tc, P, Ya, cat, NAN, G, 1e-5, NULL) == BFBCHEM_EARG,
          "NaN heat capacity");
    double Tbad = NAN;
    CHECK(bfbchem_cell_advance_coupled(c, &Ta, &Tbad, P, Ya, cat, Ccat, G, 1e-5, NULL) == BFBCHEM_ERANGE,
          "NaN catalyst temperature");
  }
  /* A stiff extreme: the catalyst far colder than the gas, 100x the conductance, a long
   * step: finite, the gas ends within its (tiny) quasi-steady excess of the catalyst. */
  {
    double Y[NSP], T = 900.0, Tc = 600.0;
    memcpy(Y, Y0, sizeof Y);
    CHECK_RC(bfbchem_cell_advance_coupled(c, &T, &Tc, P, Y, cat, Ccat, 100 * G, 1e-3, NULL));
    double s = 0.0;
    for (int i = 0; i < NSP; ++i) {
      s += Y[i];
      CHECK(Y[i] >= 0.0 && isfinite(Y[i]), "Y[%d] = %g", i, Y[i]);
    }
    CHECK(fabs(s - 1) < 1e-12 && T - Tc > 0.0 && T - Tc < 0.05 && Tc > 600.0 && Tc < 601.0,
          "stiff: T %g, T_cat %g, sum Y - 1 = %g", T, Tc, s - 1);
  }
  bfbchem_free(c);
  return test_finish("test_cell_thermal");
}
