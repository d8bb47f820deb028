/* The cell integrator, the batch and plug-flow reactors.
 *
 * State: the two reaction extents xi = (xi_METH, xi_WGS) [mol per unit basis], plus T when
 * the energy equation is on, plus the catalyst temperature T_c when the gas exchanges heat
 * with the catalyst. Amounts are n = n0 + nu xi, so C, H, O and Ar are conserved exactly by
 * construction (to round-off of one multiply-add) whatever the step. The ODE is
 *     dxi_j/dt = sigma r_j(T, p, x(xi)),   x = n / sum(n),
 *     dT/dt    = -[sum_j dH_j(T) dxi_j/dt + G (T - T_c)] / sum_i n_i cp_i(T)   (constant p)
 *     dT_c/dt  = G (T - T_c) / C_c
 * with sigma the catalyst mass per unit basis (kg_cat per kg gas for a cell or batch,
 * 1 for the plug-flow reactor whose "time" is W/F), and G, C_c the gas-catalyst
 * conductance and the catalyst heat capacity per unit basis (G = 0: the adiabatic gas).
 *
 * Why the catalyst: in a bed cell the catalyst holds thousands of times the gas's heat
 * capacity and exchanges heat with it on a time scale C_gas/G of microseconds, close to a
 * CFD step. The adiabatic gas alone heats by several K within one step near the
 * distributor and overestimates the rates by percents; a frozen T misses the transient
 * towards the quasi-steady T - T_c = q/G. Integrating both is exact for either limit.
 *
 * Backends:
 *  - Rosenbrock: RODAS4 (default, order 4(3), 6 stages) or RODAS3 (order 3(2), 4 stages),
 *    both stiffly accurate and L-stable, with the analytic Jacobian, one LU of the 2x2
 *    (up to 4x4) matrix per step and step-size control h_new = h min(6, max(0.2, 0.9 err^(-1/q))).
 *    L-stability makes any step length stable; the error control makes it accurate.
 *  - CVODE (SUNDIALS, integrate_cvode.c): variable-order BDF, Newton with the dense direct
 *    solver and the same analytic Jacobian, CVodeReInit per call.
 * Positivity: a Rosenbrock step whose amounts fall below -ptol = -1e-14 N0 is rejected and
 * cut; a CVODE result below it is moved to the nearest feasible extents; the remaining
 * |n_i| <= ptol round-off negatives are clipped on output, which changes element mass
 * fractions by at most ~1e-14 relative.
 */
#include "integrate_ode.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* f = dy/dt and (if J != NULL) J = df/dy, row-major dim x dim (integrate_ode.h). */
void bfb_ode_eval(ode_t *o, const double *y, double *f, double *J) {
  const bfbchem_t *c = o->c;
  const double T = o->adiabatic ? y[2] : o->T_fixed;
  double np[BFBCHEM_NSP], on[BFBCHEM_NSP], N = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double n = o->n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
    on[i] = n >= 0.0 ? 1.0 : 0.0; /* one-sided at n = 0: the flow points inward */
    np[i] = n > 0.0 ? n : 0.0;
    N += np[i];
  }
  const double iN = 1.0 / N, PiN = o->P_bar * iN;
  double p[BFBCHEM_NSP];
  for (int i = 0; i < BFBCHEM_NSP; ++i) p[i] = np[i] * PiN;
  double r[2], drdp[2][BFBCHEM_NSP], drdT[2];
  if (o->adiabatic) bfb_tfun(c, T, &o->tf);
  bfb_rates_tf(c, &o->tf, p, r, NULL, J ? drdp : NULL, (J && o->adiabatic) ? drdT : NULL);
  o->nf++;
  f[0] = o->sigma * r[0];
  f[1] = o->sigma * r[1];
  /* the heat the gas gives the catalyst, W per unit basis (0 without one) */
  const int coupled = o->dim == 4;
  const double G = o->G_W_K, Qcat = coupled ? G * (T - y[3]) : 0.0;
  double dH[2] = {0, 0}, dCp[2] = {0, 0}, Cp = 0.0, dCpdT = 0.0, cpR[BFBCHEM_NSP];
  if (o->adiabatic) {
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      double hRT, dcp;
      bfb_nasa(c, i, T, &cpR[i], &hRT, NULL, &dcp);
      for (int j = 0; j < 2; ++j) {
        dH[j] += bfb_nu[i][j] * hRT * BFB_R_J_MOLK * T;
        dCp[j] += bfb_nu[i][j] * cpR[i] * BFB_R_J_MOLK;
      }
      Cp += np[i] * cpR[i] * BFB_R_J_MOLK;
      dCpdT += np[i] * dcp * BFB_R_J_MOLK;
    }
    f[2] = -(dH[0] * f[0] + dH[1] * f[1] + Qcat) / Cp;
    if (coupled) f[3] = Qcat / o->Ccat_J_K;
  }
  if (!J) return;
  o->nj++;
  const int d = o->dim;
  for (int i = 0; i < d * d; ++i) J[i] = 0.0;
  double dnu[2] = {0, 0};
  for (int i = 0; i < BFBCHEM_NSP; ++i)
    for (int j = 0; j < 2; ++j) dnu[j] += on[i] * bfb_nu[i][j];
  for (int m = 0; m < 2; ++m)
    for (int j = 0; j < 2; ++j) {
      double s = 0.0;
      for (int i = 0; i < BFBCHEM_NSP; ++i) s += drdp[m][i] * PiN * (on[i] * bfb_nu[i][j] - np[i] * iN * dnu[j]);
      J[m * d + j] = o->sigma * s;
    }
  if (o->adiabatic) {
    J[0 * d + 2] = o->sigma * drdT[0];
    J[1 * d + 2] = o->sigma * drdT[1];
    const double A = dH[0] * f[0] + dH[1] * f[1] + Qcat;
    for (int j = 0; j < 2; ++j) {
      double dCp_dxi = 0.0;
      for (int i = 0; i < BFBCHEM_NSP; ++i) dCp_dxi += on[i] * bfb_nu[i][j] * cpR[i] * BFB_R_J_MOLK;
      J[2 * d + j] = -(dH[0] * J[0 * d + j] + dH[1] * J[1 * d + j]) / Cp + A / (Cp * Cp) * dCp_dxi;
    }
    J[2 * d + 2] = -(dCp[0] * f[0] + dCp[1] * f[1] + dH[0] * J[0 * d + 2] + dH[1] * J[1 * d + 2] +
                     (coupled ? G : 0.0)) / Cp +
                   A / (Cp * Cp) * dCpdT;
    if (coupled) {
      J[2 * d + 3] = G / Cp;
      J[3 * d + 2] = G / o->Ccat_J_K;
      J[3 * d + 3] = -G / o->Ccat_J_K;
    }
  }
}

double bfb_ode_min_amount(const ode_t *o, const double *y) {
  double mn = 1e300;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double n = o->n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
    if (n < mn) mn = n;
  }
  return mn;
}

/* LU with partial pivoting of a d x d matrix (d <= 4), in place; solve. */
static int lu_factor(double *A, int d, int *piv) {
  for (int k = 0; k < d; ++k) {
    int p = k;
    for (int i = k + 1; i < d; ++i)
      if (fabs(A[i * d + k]) > fabs(A[p * d + k])) p = i;
    piv[k] = p;
    if (A[p * d + k] == 0.0 || !isfinite(A[p * d + k])) return -1;
    if (p != k)
      for (int j = 0; j < d; ++j) {
        double t = A[k * d + j];
        A[k * d + j] = A[p * d + j];
        A[p * d + j] = t;
      }
    for (int i = k + 1; i < d; ++i) {
      double l = A[i * d + k] /= A[k * d + k];
      for (int j = k + 1; j < d; ++j) A[i * d + j] -= l * A[k * d + j];
    }
  }
  return 0;
}

static void lu_solve(const double *A, int d, const int *piv, const double *rdiag, double *b) {
  /* lu_factor swaps whole rows (multipliers included), so P A = L U: apply all the row
   * interchanges to b first, then the two triangular solves. */
  for (int k = 0; k < d; ++k)
    if (piv[k] != k) {
      double t = b[k];
      b[k] = b[piv[k]];
      b[piv[k]] = t;
    }
  for (int k = 0; k < d; ++k)
    for (int i = k + 1; i < d; ++i) b[i] -= A[i * d + k] * b[k];
  for (int k = d - 1; k >= 0; --k) {
    for (int j = k + 1; j < d; ++j) b[k] -= A[k * d + j] * b[j];
    b[k] *= rdiag[k];
  }
}

/* Error weights, the same for both backends (CVODE gets them through CVodeWFtolerances):
 * the extents are measured norm-wise, against atol N0 + rtol max(|xi_1|, |xi_2|) -- the
 * composition change integrated over the call, i.e. the CFD source term, relative to its
 * own size (atol in mole-fraction units times the total amount N0 is the absolute floor);
 * T against rtol |T| + atol * 1000 K. */
void bfb_ode_err_scales(const ode_t *o, const double *y0, const double *y1, double rtol,
                        double atol, double N0, double *sc) {
  double m = fmax(fmax(fabs(y0[0]), fabs(y0[1])), fmax(fabs(y1[0]), fabs(y1[1])));
  sc[0] = sc[1] = atol * N0 + rtol * m;
  for (int j = 2; j < o->dim; ++j) sc[j] = rtol * fmax(fabs(y0[j]), fabs(y1[j])) + atol * 1e3;
}

/* Weighted RMS norm of an increment e of the state (xi_1, xi_2[, T]). */
static double err_norm(const ode_t *o, const double *y0, const double *y1, const double *e,
                       double rtol, double atol, double N0) {
  double sc[BFB_ODE_MAXDIM], s = 0.0;
  bfb_ode_err_scales(o, y0, y1, rtol, atol, N0, sc);
  for (int j = 0; j < o->dim; ++j) s += (e[j] / sc[j]) * (e[j] / sc[j]);
  return sqrt(s / o->dim);
}

/* Rosenbrock tableaus in the form (Hairer & Wanner, Solving ODEs II, Sec. IV.7; KPP)
 *   (I/(h gamma) - J) K_i = f(y + sum_{j<i} A_ij K_j) + sum_{j<i} C_ij K_j / h,
 *   y_new = y + sum_i M_i K_i,   error estimate sum_i E_i K_i.
 * RODAS3: Sandu et al., Atmos. Environ. 31 (1997) 3459 -- 4 stages, order 3(2), stiffly
 *   accurate, L-stable, 3 new f per step.
 * RODAS4: Hairer & Wanner (1996), the RODAS code -- 6 stages, order 4(3), stiffly
 *   accurate, L-stable, 5 new f per step. Coefficients as tabulated in KPP / RODAS. */
typedef struct {
  int s;           /* stages */
  double gamma;
  double A[6][6], C[6][6], M[6], E[6];
  int newf[6];     /* stage needs a new f evaluation */
  double elo;      /* order of the error estimate + 1, for the step-size exponent */
} ros_tab_t;

static const ros_tab_t RODAS3 = {
    4, 0.5,
    {{0}, {0.0}, {2.0, 0.0}, {2.0, 0.0, 1.0}},
    {{0}, {4.0}, {1.0, -1.0}, {1.0, -1.0, -8.0 / 3.0}},
    {2.0, 0.0, 1.0, 1.0},
    {0.0, 0.0, 0.0, 1.0},
    {1, 0, 1, 1},
    3.0};

static const ros_tab_t RODAS4 = {
    6, 0.25,
    {{0},
     {1.544},
     {0.9466785280815826, 0.2557011698983284},
     {3.314825187068521, 2.896124015972201, 0.9986419139977817},
     {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950},
     {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 1.0}},
    {{0},
     {-5.6688},
     {-2.430093356833875, -0.2063599157091915},
     {-0.1073529058151375, -9.594562251023355, -20.47028614809616},
     {7.496443313967647, -10.24680431464352, -33.99990352819905, 11.70890893206160},
     {8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136, -6.058818238834054}},
    {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 1.0, 1.0},
    {0.0, 0.0, 0.0, 0.0, 0.0, 1.0},
    {1, 1, 1, 1, 1, 1},
    4.0};

/* A span so short that tend |J| is below round-off: one explicit Euler step is exact to
 * machine precision there, while the implicit stages' 1/(gamma h) overflows (a W/F of
 * 1e-320 kg_cat s/mol made the iteration matrix "singular"). 1: y advanced, 0: integrate. */
static int negligible_span(const ode_t *o, double *y, double tend, const double *f0, const double *J) {
  const int d = o->dim;
  double Jmax = 0.0, yn[BFB_ODE_MAXDIM];
  for (int i = 0; i < d * d; ++i)
    if (!(fabs(J[i]) <= Jmax)) Jmax = fabs(J[i]); /* NaN too: then not negligible */
  if (!(tend * Jmax * d <= DBL_EPSILON)) return 0;
  for (int i = 0; i < d; ++i)
    if (!isfinite(yn[i] = y[i] + tend * f0[i])) return 0;
  if (bfb_ode_min_amount(o, yn) < -o->ptol) return 0;
  memcpy(y, yn, sizeof(double) * (size_t)d);
  return 1;
}

/* Initial step: a fraction rtol^(1/(q+1)) of the shortest depletion time n_i/|dn_i/dt| of
 * a consumed species (and of T/|dT/dt|), the time scale on which the smooth solution
 * changes; stiff transients faster than that are absorbed by the L-stable method or cut
 * by the error control. Not limited by atol: the extents start at 0. */
static double initial_step(const ode_t *o, const double *y, const double *f0, double tend, double rtol,
                           double elo) {
  double tau = 1e300;
  for (int i = 0; i < BFBCHEM_NSP - 1; ++i) {
    double n = o->n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
    double dn = bfb_nu[i][0] * f0[0] + bfb_nu[i][1] * f0[1];
    if (dn < 0.0 && n > 0.0 && n / -dn < tau) tau = n / -dn;
  }
  if (o->adiabatic && f0[2] != 0.0 && y[2] / fabs(f0[2]) < tau) tau = y[2] / fabs(f0[2]);
  double h = tend;
  if (tau < 1e300) {
    double h0 = 0.5 * tau * pow(rtol, 1.0 / (elo + 1.0));
    if (h0 < h) h = h0;
  }
  return h;
}

static int rosenbrock(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st, double N0) {
  const ros_tab_t *tb = c->ros_method == BFBCHEM_RODAS3 ? &RODAS3 : &RODAS4;
  const int d = o->dim, ns = tb->s;
  const double rtol = c->rtol, atol = c->atol, gam = tb->gamma, expo = -1.0 / tb->elo;
  enum { D = BFB_ODE_MAXDIM };
  double f0[D], J[D * D], Mx[D * D], K[6][D], Yt[D], Ft[D], yn[D], er[D];
  int piv[D];
  bfb_ode_eval(o, y, f0, J);
  if (negligible_span(o, y, tend, f0, J)) {
    st->steps++;
    return BFBCHEM_SUCCESS;
  }
  double t = 0.0, h = initial_step(o, y, f0, tend, rtol, tb->elo);
  int last_rejected = 0;
  while (t < tend) {
    if (st->steps + st->rejected >= c->max_steps)
      return bfb_fail(c, BFBCHEM_EMAXSTEPS, "Rosenbrock: more than %ld steps (t = %g of %g s)", c->max_steps, t, tend);
    int last = 0;
    if (t + h >= tend) {
      h = tend - t;
      last = 1;
    }
    const double ih = 1.0 / h, ihg = ih / gam;
    for (int i = 0; i < d * d; ++i) Mx[i] = -J[i];
    for (int i = 0; i < d; ++i) Mx[i * d + i] += ihg;
    if (lu_factor(Mx, d, piv) != 0) {
      h *= 0.25;
      st->rejected++;
      last_rejected = 1;
      if (!(t + h > t)) return bfb_fail(c, BFBCHEM_ECONV, "Rosenbrock: singular iteration matrix");
      continue;
    }
    /* the pivots' reciprocals, so that the 6 solves of a step multiply instead of divide */
    double rdiag[BFB_ODE_MAXDIM];
    for (int i = 0; i < d; ++i) rdiag[i] = 1.0 / Mx[i * d + i];
    for (int is = 0; is < ns; ++is) {
      if (is == 0) {
        memcpy(Ft, f0, sizeof(double) * (size_t)d);
      } else if (tb->newf[is]) {
        for (int i = 0; i < d; ++i) {
          double v = y[i];
          for (int j = 0; j < is; ++j) v += tb->A[is][j] * K[j][i];
          Yt[i] = v;
        }
        bfb_ode_eval(o, Yt, Ft, NULL);
      }
      for (int i = 0; i < d; ++i) {
        double v = Ft[i];
        for (int j = 0; j < is; ++j) v += tb->C[is][j] * ih * K[j][i];
        K[is][i] = v;
      }
      lu_solve(Mx, d, piv, rdiag, K[is]);
    }
    for (int i = 0; i < d; ++i) {
      double v = y[i], e = 0.0;
      for (int j = 0; j < ns; ++j) {
        v += tb->M[j] * K[j][i];
        e += tb->E[j] * K[j][i];
      }
      yn[i] = v;
      er[i] = e;
    }
    double err = err_norm(o, y, yn, er, rtol, atol, N0);
    int finite = isfinite(err);
    for (int i = 0; i < d; ++i) finite = finite && isfinite(yn[i]);
    if (finite && err <= 1.0 && bfb_ode_min_amount(o, yn) >= -o->ptol) {
      t = last ? tend : t + h;
      memcpy(y, yn, sizeof(double) * (size_t)d);
      st->steps++;
      if (t < tend) bfb_ode_eval(o, y, f0, J);
      double fac = err > 0.0 ? 0.9 * pow(err, expo) : 6.0;
      if (fac > 6.0) fac = 6.0;
      if (fac < 0.2) fac = 0.2;
      if (last_rejected && fac > 1.0) fac = 1.0;
      h *= fac;
      last_rejected = 0;
    } else {
      st->rejected++;
      double fac = 0.25; /* non-finite stage or positivity failure */
      if (finite && err > 1.0) {
        fac = 0.9 * pow(err, expo);
        if (fac < 0.2) fac = 0.2;
      }
      h *= fac;
      last_rejected = 1;
      /* underflow relative to t, not to tend: the p_H2 -> 0 face with CH4 + H2O present at
       * high p and catalyst loading has an initial transient ~1e-22 s long (the regularised
       * reverse rate of Eq. (16) is ~1e13 mol/(s kg_cat)), which must be resolved from t = 0 */
      if (!(t + h > t))
        return bfb_fail(c, BFBCHEM_ECONV, "Rosenbrock: step size underflow at t = %g s", t);
    }
  }
  return BFBCHEM_SUCCESS;
}

/* The gas temperature at which the final composition n has the enthalpy H0_R (J per unit
 * basis, divided by R): Newton from T_start. */
static int energy_temperature(bfbchem_t *c, const double n[BFBCHEM_NSP], double H0_R, double T_start,
                              double *T_out) {
  double Tn = T_start;
  for (int it = 0; it < 50 && isfinite(Tn); ++it) {
    double H = 0.0, Cp = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      double cpR, hRT;
      bfb_nasa(c, i, Tn, &cpR, &hRT, NULL, NULL);
      H += n[i] * hRT * Tn;
      Cp += n[i] * cpR;
    }
    double dT = -(H - H0_R) / Cp;
    Tn += dT;
    if (Tn < 0.5 * c->Tmin) Tn = 0.5 * c->Tmin;
    if (fabs(dT) < 1e-12 * Tn) {
      if (Tn < c->Tmin || Tn > c->Tmax) break;
      *T_out = Tn;
      return BFBCHEM_SUCCESS;
    }
  }
  return bfb_fail(c, BFBCHEM_ERANGE, "adiabatic temperature %g K left the data range [%g, %g] K", Tn, c->Tmin, c->Tmax);
}

int bfb_integrate(bfbchem_t *c, const double n0[BFBCHEM_NSP], double *T, double p_Pa, double sigma,
                  double t_s, int adiabatic, bfb_catalyst_heat_t *cat, double xi[2], bfbchem_stats_t *st) {
  ode_t o;
  memset(&o, 0, sizeof o);
  o.c = c;
  double N0 = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) N0 += (o.n0[i] = n0[i]);
  o.P_bar = p_Pa / BFB_PA_PER_BAR;
  o.sigma = sigma;
  o.T_fixed = *T;
  o.adiabatic = adiabatic != 0;
  const int coupled = o.adiabatic && cat && cat->G_W_K > 0.0;
  o.dim = coupled ? 4 : adiabatic ? 3 : 2;
  if (coupled) {
    o.G_W_K = cat->G_W_K;
    o.Ccat_J_K = cat->C_J_K;
  }
  o.ptol = 1e-14 * N0; /* independent of atol: the output clip must stay below 1e-12 */
  o.rtol = c->rtol;
  o.atol = c->atol;
  o.N0 = N0;
  bfb_tfun(c, *T, &o.tf);
  double y[BFB_ODE_MAXDIM] = {0.0, 0.0, *T, coupled ? cat->T_K : 0.0};
  int rc = BFBCHEM_SUCCESS;
  /* With the catalyst, the gas relaxes towards it even where nothing reacts */
  if (t_s > 0.0 && (sigma > 0.0 || coupled)) {
    if (c->backend == BFBCHEM_CVODE) {
#ifdef BFBCHEM_HAVE_CVODE
      rc = bfb_cvode_integrate(c, &o, y, t_s, st, N0);
#else
      rc = bfb_fail(c, BFBCHEM_ENOBACKEND, "libbfbchem was built without CVODE");
#endif
    } else {
      rc = rosenbrock(c, &o, y, t_s, st, N0);
    }
  }
  st->rhs_evals += o.nf;
  st->jac_evals += o.nj;
  if (rc) return rc;
  for (int i = 0; i < o.dim; ++i)
    if (!isfinite(y[i])) return bfb_fail(c, BFBCHEM_ECONV, "integrator produced a non-finite state");
  if (adiabatic) {
    /* Energy is conserved exactly, like the elements: the final T is the one at which the
     * final composition has the initial enthalpy less the heat the catalyst took,
     * sum n_i h_i(T) = H0 - C_c (T_c - T_c0) (Newton from the integrated T, which agrees
     * with it to the tolerance). */
    double H0_R = 0.0, n[BFBCHEM_NSP];
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      double hRT;
      bfb_nasa(c, i, *T, NULL, &hRT, NULL, NULL);
      H0_R += n0[i] * hRT * *T;
      double v = n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
      n[i] = v > 0.0 ? v : 0.0;
    }
    if (coupled) H0_R -= cat->C_J_K * (y[3] - cat->T_K) / BFB_R_J_MOLK;
    if ((rc = energy_temperature(c, n, H0_R, y[2], T))) return rc;
    if (coupled) cat->T_K = y[3];
  }
  xi[0] = y[0];
  xi[1] = y[1];
  return BFBCHEM_SUCCESS;
}

static void final_amounts(const double n0[BFBCHEM_NSP], const double xi[2], double n[BFBCHEM_NSP]) {
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double v = n0[i] + bfb_nu[i][0] * xi[0] + bfb_nu[i][1] * xi[1];
    n[i] = v > 0.0 ? v : 0.0;
  }
}

static double element_change(const bfbchem_t *c, const double Y0[BFBCHEM_NSP], const double Y1[BFBCHEM_NSP]) {
  double Z0[BFBCHEM_NEL], Z1[BFBCHEM_NEL], e = 0.0;
  bfbchem_element_mass_fractions(c, Y0, Z0);
  bfbchem_element_mass_fractions(c, Y1, Z1);
  for (int k = 0; k < BFBCHEM_NEL; ++k) {
    double d = fabs(Z1[k] - Z0[k]);
    double rel = Z0[k] > 0.0 ? d / Z0[k] : d;
    if (rel > e) e = rel;
  }
  return e;
}

/* The cell integration of bfbchem_cell_advance(_coupled): cat_heat NULL, or the catalyst
 * per m3 of gas (G_W_K in W/(m3 K), C_J_K in J/(m3 K)) and its temperature (in/out). */
static int cell_advance(bfbchem_t *c, double *T_K, double p_Pa, double Y[BFBCHEM_NSP], double cat_kg_m3,
                        double dt_s, int adiabatic, bfb_catalyst_heat_t *cat_heat, bfbchem_stats_t *stats) {
  bfbchem_stats_t local;
  bfbchem_stats_t *st = stats ? stats : &local;
  memset(st, 0, sizeof *st);
  /* No catalyst: nothing to do -- decided before any other work so that the (many)
   * catalyst-free cells of the freeboard cost one comparison. */
  if (!(cat_kg_m3 > 0.0)) {
    if (isnan(cat_kg_m3)) /* a NaN loading is an error, not a catalyst-free cell (review) */
      return bfb_fail(c, BFBCHEM_EARG, "cell_advance: catalyst loading is NaN");
    st->skipped = 1;
    return BFBCHEM_SUCCESS;
  }
  if (!c || !T_K || !Y) return BFBCHEM_EARG;
  if (!isfinite(dt_s) || dt_s < 0.0 || !isfinite(cat_kg_m3))
    return bfb_fail(c, BFBCHEM_EARG, "cell_advance: dt = %g s and catalyst = %g kg/m3 must be finite, dt >= 0", dt_s, cat_kg_m3);
  int rc = bfbchem_check_Tp(c, *T_K, p_Pa);
  if (rc) return rc;
  if ((rc = bfbchem_check_fractions(c, Y))) return rc;
  double n0[BFBCHEM_NSP], Ninv = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) Ninv += (n0[i] = Y[i] / c->M[i]); /* mol per kg gas */
  const double rho = p_Pa / (Ninv * BFB_R_J_MOLK * *T_K);                 /* kg/m3 */
  double xi[2], T = *T_K;
  /* per kg of gas, as the catalyst mass: the ratio to the gas is frozen over the step */
  bfb_catalyst_heat_t per_kg, *cat = NULL;
  if (cat_heat) {
    per_kg.G_W_K = cat_heat->G_W_K / rho;
    per_kg.C_J_K = cat_heat->C_J_K / rho;
    per_kg.T_K = cat_heat->T_K;
    cat = &per_kg;
  }
  if ((rc = bfb_integrate(c, n0, &T, p_Pa, cat_kg_m3 / rho, dt_s, adiabatic, cat, xi, st))) return rc;
  double n[BFBCHEM_NSP], Yn[BFBCHEM_NSP], m = 0.0;
  final_amounts(n0, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) m += n[i] * c->M[i];
  for (int i = 0; i < BFBCHEM_NSP; ++i) Yn[i] = n[i] * c->M[i] / m;
  st->element_err = element_change(c, Y, Yn);
  memcpy(Y, Yn, sizeof Yn);
  *T_K = T;
  if (cat_heat) cat_heat->T_K = per_kg.T_K;
  return BFBCHEM_SUCCESS;
}

int bfbchem_cell_advance(bfbchem_t *c, double *T_K, double p_Pa, double Y[BFBCHEM_NSP], double cat_kg_m3,
                         double dt_s, int adiabatic, bfbchem_stats_t *stats) {
  return cell_advance(c, T_K, p_Pa, Y, cat_kg_m3, dt_s, adiabatic, NULL, stats);
}

int bfbchem_cell_advance_coupled(bfbchem_t *c, double *T_K, double *T_cat_K, double p_Pa, double Y[BFBCHEM_NSP],
                                 double cat_kg_m3, double cat_cp_J_m3K, double conductance_W_m3K, double dt_s,
                                 bfbchem_stats_t *stats) {
  if (!c || !T_cat_K) return BFBCHEM_EARG;
  if (!(conductance_W_m3K >= 0.0) || !isfinite(conductance_W_m3K) || !(cat_cp_J_m3K >= 0.0) ||
      !isfinite(cat_cp_J_m3K) || (conductance_W_m3K > 0.0 && !(cat_cp_J_m3K > 0.0)))
    return bfb_fail(c, BFBCHEM_EARG,
                    "cell_advance_coupled: conductance %g W/(m3 K) and catalyst heat capacity %g J/(m3 K) "
                    "must be finite and >= 0, the heat capacity > 0 where the conductance is",
                    conductance_W_m3K, cat_cp_J_m3K);
  if (conductance_W_m3K > 0.0 && (!isfinite(*T_cat_K) || *T_cat_K < c->Tmin || *T_cat_K > c->Tmax))
    return bfb_fail(c, BFBCHEM_ERANGE, "cell_advance_coupled: catalyst temperature %g K outside [%g, %g] K",
                    *T_cat_K, c->Tmin, c->Tmax);
  bfb_catalyst_heat_t cat = {conductance_W_m3K, cat_cp_J_m3K, *T_cat_K};
  const int rc = cell_advance(c, T_K, p_Pa, Y, cat_kg_m3, dt_s, 1, &cat, stats);
  if (rc == BFBCHEM_SUCCESS) *T_cat_K = cat.T_K;
  return rc;
}

int bfbchem_batch(bfbchem_t *c, double *T_K, double p_Pa, double X[BFBCHEM_NSP], double cat_kg_per_kg,
                  double t_s, int adiabatic, bfbchem_stats_t *stats) {
  bfbchem_stats_t local;
  bfbchem_stats_t *st = stats ? stats : &local;
  memset(st, 0, sizeof *st);
  if (!c || !T_K || !X) return BFBCHEM_EARG;
  if (!isfinite(t_s) || t_s < 0.0 || !isfinite(cat_kg_per_kg) || cat_kg_per_kg < 0.0)
    return bfb_fail(c, BFBCHEM_EARG, "batch: time %g s and catalyst loading %g kg/kg must be finite and >= 0", t_s, cat_kg_per_kg);
  int rc = bfbchem_check_Tp(c, *T_K, p_Pa);
  if (rc) return rc;
  if ((rc = bfbchem_check_fractions(c, X))) return rc;
  double M = 0.0, n0[BFBCHEM_NSP], Y0[BFBCHEM_NSP], Y1[BFBCHEM_NSP];
  for (int i = 0; i < BFBCHEM_NSP; ++i) M += X[i] * c->M[i];
  for (int i = 0; i < BFBCHEM_NSP; ++i) n0[i] = X[i] / M; /* mol per kg gas */
  double xi[2], T = *T_K;
  if ((rc = bfb_integrate(c, n0, &T, p_Pa, cat_kg_per_kg, t_s, adiabatic, NULL, xi, st))) return rc;
  double n[BFBCHEM_NSP], N = 0.0;
  final_amounts(n0, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += n[i];
  bfbchem_X_to_Y(c, X, Y0);
  for (int i = 0; i < BFBCHEM_NSP; ++i) X[i] = n[i] / N;
  bfbchem_X_to_Y(c, X, Y1);
  st->element_err = element_change(c, Y0, Y1);
  *T_K = T;
  return BFBCHEM_SUCCESS;
}

int bfbchem_pfr(bfbchem_t *c, double T_K, double p_Pa, double X[BFBCHEM_NSP], double W_over_F,
                bfbchem_stats_t *stats) {
  bfbchem_stats_t local;
  bfbchem_stats_t *st = stats ? stats : &local;
  memset(st, 0, sizeof *st);
  if (!c || !X) return BFBCHEM_EARG;
  if (!isfinite(W_over_F) || W_over_F < 0.0)
    return bfb_fail(c, BFBCHEM_EARG, "pfr: W/F = %g kg_cat s/mol must be finite and >= 0", W_over_F);
  int rc = bfbchem_check_Tp(c, T_K, p_Pa);
  if (rc) return rc;
  if ((rc = bfbchem_check_fractions(c, X))) return rc;
  /* Basis: one mole of feed; d xi_j / d(W/F) = r_j. */
  double xi[2], T = T_K, n[BFBCHEM_NSP], N = 0.0, Y0[BFBCHEM_NSP], Y1[BFBCHEM_NSP];
  if ((rc = bfb_integrate(c, X, &T, p_Pa, 1.0, W_over_F, 0, NULL, xi, st))) return rc;
  final_amounts(X, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += n[i];
  bfbchem_X_to_Y(c, X, Y0);
  for (int i = 0; i < BFBCHEM_NSP; ++i) X[i] = n[i] / N;
  bfbchem_X_to_Y(c, X, Y1);
  st->element_err = element_change(c, Y0, Y1);
  return BFBCHEM_SUCCESS;
}
