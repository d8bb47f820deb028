/* The cell integrator, the batch and plug-flow reactors.
 *
 * State: the two reaction extents xi = (xi_METH, xi_WGS) [mol per unit basis], plus T when
 * the energy equation is on. Amounts are n = n0 + nu xi, so C, H, O and Ar are conserved
 * exactly by construction (to round-off of one multiply-add) whatever the step. The ODE is
 *     dxi_j/dt = sigma r_j(T, p, x(xi)),   x = n / sum(n),
 *     dT/dt    = -sum_j dH_j(T) dxi_j/dt / sum_i n_i cp_i(T)      (adiabatic, constant p)
 * with sigma the catalyst mass per unit basis (kg_cat per kg gas for a cell or batch,
 * 1 for the plug-flow reactor whose "time" is W/F).
 *
 * Backends:
 *  - Rosenbrock: RODAS4 (default, order 4(3), 6 stages) or RODAS3 (order 3(2), 4 stages),
 *    both stiffly accurate and L-stable, with the analytic Jacobian, one LU of the 2x2
 *    (3x3) matrix per step and step-size control h_new = h min(6, max(0.2, 0.9 err^(-1/q))).
 *    L-stability makes any step length stable; the error control makes it accurate.
 *  - CVODE (SUNDIALS): variable-order BDF, Newton with the dense direct solver and the
 *    same analytic Jacobian, CVodeReInit per call.
 * Positivity: a Rosenbrock step whose amounts fall below -ptol = -1e-14 N0 is rejected and
 * cut; a CVODE result below it is moved to the nearest feasible extents (project_feasible); the
 * remaining |n_i| <= ptol round-off negatives are clipped on output, which changes element
 * mass fractions by at most ~1e-14 relative.
 */
#include "bfbchem_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef BFBCHEM_HAVE_CVODE
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#endif

typedef struct {
  const bfbchem_t *c;
  double n0[BFBCHEM_NSP];
  double P_bar;
  double sigma;
  double T_fixed;
  int adiabatic;
  int dim;
  double ptol; /* positivity tolerance on amounts */
  double rtol, atol, N0; /* error weights (err_scales) */
  long nf, nj;
  bfb_tfun_t tf; /* T-dependent rate factors, fixed for an isothermal integration */
} ode_t;

/* f = dy/dt and (if J != NULL) J = df/dy, row-major dim x dim. */
static void ode_eval(ode_t *o, const double *y, double *f, double *J) {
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
    f[2] = -(dH[0] * f[0] + dH[1] * f[1]) / Cp;
  }
  if (!J) return;
  o->nj++;
  const int d = o->dim;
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
    const double A = dH[0] * f[0] + dH[1] * f[1];
    for (int j = 0; j < 2; ++j) {
      double dCp_dxi = 0.0;
      for (int i = 0; i < BFBCHEM_NSP; ++i) dCp_dxi += on[i] * bfb_nu[i][j] * cpR[i] * BFB_R_J_MOLK;
      J[2 * d + j] = -(dH[0] * J[0 * d + j] + dH[1] * J[1 * d + j]) / Cp + A / (Cp * Cp) * dCp_dxi;
    }
    J[2 * d + 2] = -(dCp[0] * f[0] + dCp[1] * f[1] + dH[0] * J[0 * d + 2] + dH[1] * J[1 * d + 2]) / Cp +
                   A / (Cp * Cp) * dCpdT;
  }
}

static double min_amount(const ode_t *o, const double *y) {
  double mn = 1e300;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double n = o->n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
    if (n < mn) mn = n;
  }
  return mn;
}

/* LU with partial pivoting of a d x d matrix (d <= 3), in place; solve. */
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
static void err_scales(const ode_t *o, const double *y0, const double *y1, double rtol, double atol,
                       double N0, double sc[3]) {
  double m = fmax(fmax(fabs(y0[0]), fabs(y0[1])), fmax(fabs(y1[0]), fabs(y1[1])));
  sc[0] = sc[1] = atol * N0 + rtol * m;
  if (o->adiabatic) sc[2] = rtol * fmax(fabs(y0[2]), fabs(y1[2])) + atol * 1e3;
}

/* Weighted RMS norm of an increment e of the state (xi_1, xi_2[, T]). */
static double err_norm(const ode_t *o, const double *y0, const double *y1, const double *e,
                       double rtol, double atol, double N0) {
  double sc[3], s = 0.0;
  err_scales(o, y0, y1, rtol, atol, N0, sc);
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

static int rosenbrock(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st, double N0) {
  const ros_tab_t *tb = c->ros_method == BFBCHEM_RODAS3 ? &RODAS3 : &RODAS4;
  const int d = o->dim, ns = tb->s;
  const double rtol = c->rtol, atol = c->atol, gam = tb->gamma, expo = -1.0 / tb->elo;
  double f0[3], J[9], Mx[9], K[6][3], Yt[3], Ft[3], yn[3], er[3];
  int piv[3];
  ode_eval(o, y, f0, J);
  double t = 0.0;
  /* Initial step: a fraction rtol^(1/(q+1)) of the shortest depletion time n_i/|dn_i/dt| of
   * a consumed species (and of T/|dT/dt|), the time scale on which the smooth solution
   * changes; stiff transients faster than that are absorbed by the L-stable method or cut
   * by the error control. Not limited by atol: the extents start at 0. */
  double tau = 1e300;
  for (int i = 0; i < BFBCHEM_NSP - 1; ++i) {
    double n = o->n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
    double dn = bfb_nu[i][0] * f0[0] + bfb_nu[i][1] * f0[1];
    if (dn < 0.0 && n > 0.0 && n / -dn < tau) tau = n / -dn;
  }
  if (o->adiabatic && f0[2] != 0.0 && y[2] / fabs(f0[2]) < tau) tau = y[2] / fabs(f0[2]);
  double h = tend;
  if (tau < 1e300) {
    double h0 = 0.5 * tau * pow(rtol, 1.0 / (tb->elo + 1.0));
    if (h0 < h) h = h0;
  }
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
    double rdiag[3];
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
        ode_eval(o, Yt, Ft, NULL);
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
    if (finite && err <= 1.0 && min_amount(o, yn) >= -o->ptol) {
      t = last ? tend : t + h;
      memcpy(y, yn, sizeof(double) * (size_t)d);
      st->steps++;
      if (t < tend) ode_eval(o, y, f0, J);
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

/* ---- CVODE backend ------------------------------------------------------ */
#ifdef BFBCHEM_HAVE_CVODE
struct bfb_cvode {
  SUNContext ctx;
  N_Vector y, abstol;
  SUNMatrix A;
  SUNLinearSolver LS;
  void *mem;
  ode_t ode;
};

static int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud) {
  (void)t;
  ode_t *o = ud;
  /* amounts are clipped at 0 inside ode_eval (a continuous extension of the rates); the
   * result is brought back to n >= 0 after the call (cvode_integrate) */
  ode_eval(o, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), NULL);
  return 0;
}

/* CVODE error weights: the Rosenbrock weights at the current state (err_scales). */
static int cv_ewt(N_Vector y, N_Vector ewt, void *ud) {
  ode_t *o = ud;
  double *yy = N_VGetArrayPointer(y), *w = N_VGetArrayPointer(ewt), sc[3];
  err_scales(o, yy, yy, o->rtol, o->atol, o->N0, sc);
  for (int j = 0; j < o->dim; ++j) w[j] = 1.0 / sc[j];
  return 0;
}

static int cv_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix Jm, void *ud, N_Vector t1,
                  N_Vector t2, N_Vector t3) {
  (void)t; (void)fy; (void)t1; (void)t2; (void)t3;
  ode_t *o = ud;
  double f[3], J[9];
  ode_eval(o, N_VGetArrayPointer(y), f, J);
  o->nf--; /* the Jacobian call's f is a by-product, not an RHS evaluation CVODE asked for */
  for (int i = 0; i < o->dim; ++i)
    for (int j = 0; j < o->dim; ++j) SM_ELEMENT_D(Jm, i, j) = J[i * o->dim + j];
  return 0;
}

static void cv_err(int code, const char *module, const char *function, char *msg, void *ud) {
  (void)code;
  bfbchem_t *c = ud;
  bfb_fail(c, BFBCHEM_ECVODE, "CVODE %s/%s: %s", module, function, msg);
}

static struct bfb_cvode *cv_create(bfbchem_t *c, int dim) {
  struct bfb_cvode *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  if (SUNContext_Create(NULL, &w->ctx) != 0) goto fail;
  w->y = N_VNew_Serial(dim, w->ctx);
  w->abstol = N_VNew_Serial(dim, w->ctx);
  if (!w->y || !w->abstol) goto fail;
  N_VConst(0.0, w->y);
  w->mem = CVodeCreate(CV_BDF, w->ctx);
  if (!w->mem) goto fail;
  if (CVodeInit(w->mem, cv_rhs, 0.0, w->y) != CV_SUCCESS) goto fail;
  w->A = SUNDenseMatrix(dim, dim, w->ctx);
  w->LS = SUNLinSol_Dense(w->y, w->A, w->ctx);
  if (!w->A || !w->LS) goto fail;
  if (CVodeSetLinearSolver(w->mem, w->LS, w->A) != CV_SUCCESS) goto fail;
  if (CVodeSetJacFn(w->mem, cv_jac) != CV_SUCCESS) goto fail;
  CVodeSetUserData(w->mem, &w->ode);
  CVodeSetErrHandlerFn(w->mem, cv_err, c);
  return w;
fail:
  if (w->mem) CVodeFree(&w->mem);
  if (w->LS) SUNLinSolFree(w->LS);
  if (w->A) SUNMatDestroy(w->A);
  if (w->y) N_VDestroy(w->y);
  if (w->abstol) N_VDestroy(w->abstol);
  if (w->ctx) SUNContext_Free(&w->ctx);
  free(w);
  return NULL;
}

void bfb_cvode_free(bfbchem_t *c) {
  for (int i = 0; i < 2; ++i) {
    struct bfb_cvode *w = c->cv[i];
    if (!w) continue;
    CVodeFree(&w->mem);
    SUNLinSolFree(w->LS);
    SUNMatDestroy(w->A);
    N_VDestroy(w->y);
    N_VDestroy(w->abstol);
    SUNContext_Free(&w->ctx);
    free(w);
    c->cv[i] = NULL;
  }
}

int bfbchem_cvode_available(void) { return 1; }

static int cvode_run(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st, double N0);

/* Positivity for CVODE: BDF steps are not positivity preserving, and refusing negative
 * states in the right-hand side does not work (CVODE accepts corrector iterates it never
 * evaluates, then fails repeatedly). So CVODE integrates the clipped, continuous extension
 * of the rates, and a result with an amount below -ptol is replaced by the nearest point
 * (Euclidean, in extent space) of the feasible polygon {n0 + nu xi >= 0}: the minimiser of
 * this small QP lies on one constraint line or at a vertex, so the candidates are
 * enumerated. It stays in extent space -- elements are still conserved exactly -- and moves
 * the result by about the size of the violation, i.e. within the tolerance. */
static void project_feasible(const ode_t *o, double *y) {
  if (min_amount(o, y) >= -o->ptol) return;
  double best[2] = {0.0, 0.0}, bestd = 1e300; /* xi = 0 (the start) is always feasible */
  if (min_amount(o, best) >= -o->ptol) bestd = y[0] * y[0] + y[1] * y[1];
  for (int a = 0; a < BFBCHEM_NSP - 1; ++a) {
    const double *va = bfb_nu[a];
    double na = o->n0[a] + va[0] * y[0] + va[1] * y[1], vv = va[0] * va[0] + va[1] * va[1];
    double cand[2] = {y[0] - na / vv * va[0], y[1] - na / vv * va[1]}; /* onto line a */
    double d = (cand[0] - y[0]) * (cand[0] - y[0]) + (cand[1] - y[1]) * (cand[1] - y[1]);
    if (d < bestd && min_amount(o, cand) >= -o->ptol) { bestd = d; best[0] = cand[0]; best[1] = cand[1]; }
    for (int b = a + 1; b < BFBCHEM_NSP - 1; ++b) { /* vertex a-b */
      const double *vb = bfb_nu[b];
      double det = va[0] * vb[1] - va[1] * vb[0];
      if (fabs(det) < 1e-12) continue;
      double v[2] = {(-o->n0[a] * vb[1] + o->n0[b] * va[1]) / det, (-o->n0[b] * va[0] + o->n0[a] * vb[0]) / det};
      d = (v[0] - y[0]) * (v[0] - y[0]) + (v[1] - y[1]) * (v[1] - y[1]);
      if (d < bestd && min_amount(o, v) >= -o->ptol) { bestd = d; best[0] = v[0]; best[1] = v[1]; }
    }
  }
  y[0] = best[0];
  y[1] = best[1];
}

/* A projection that moves the result by more than ~10 tolerances means CVODE left the
 * feasible set far (loose tolerances on a stiff, nonlinear cell): the call is repeated with
 * rtol and atol 100x tighter, at most twice. */
static int cvode_integrate(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st, double N0) {
  const double y0[3] = {y[0], y[1], o->dim == 3 ? y[2] : 0.0};
  const double rt0 = c->rtol, at0 = c->atol;
  int rc = BFBCHEM_SUCCESS;
  for (int attempt = 0; attempt < 3; ++attempt) {
    double yt[3] = {y0[0], y0[1], y0[2]};
    rc = cvode_run(c, o, yt, tend, st, N0);
    if (rc) break;
    double yp[3] = {yt[0], yt[1], yt[2]};
    project_feasible(o, yp);
    double moved = fabs(yp[0] - yt[0]) + fabs(yp[1] - yt[1]);
    double tol = c->atol * N0 + c->rtol * fmax(fabs(yt[0]), fabs(yt[1]));
    memcpy(y, yp, sizeof(double) * (size_t)o->dim);
    if (moved <= 10.0 * tol || attempt == 2) break;
    c->rtol *= 1e-2;
    c->atol *= 1e-2;
    o->rtol = c->rtol;
    o->atol = c->atol;
  }
  c->rtol = o->rtol = rt0;
  c->atol = o->atol = at0;
  return rc;
}

static int cvode_run(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st, double N0) {
  int slot = o->dim == 3;
  if (!c->cv[slot] && !(c->cv[slot] = cv_create(c, o->dim)))
    return bfb_fail(c, BFBCHEM_ENOMEM, "CVODE: cannot create the work space");
  struct bfb_cvode *w = c->cv[slot];
  w->ode = *o;
  double *yy = N_VGetArrayPointer(w->y);
  for (int i = 0; i < o->dim; ++i) yy[i] = y[i];
  (void)N0;
  if (CVodeReInit(w->mem, 0.0, w->y) != CV_SUCCESS) return BFBCHEM_ECVODE;
  CVodeWFtolerances(w->mem, cv_ewt);
  CVodeSetMaxNumSteps(w->mem, c->max_steps);
  CVodeSetStopTime(w->mem, tend);
  sunrealtype tret = 0.0;
  int flag = CVode(w->mem, tend, w->y, &tret, CV_NORMAL);
  long ns = 0, nf = 0, nj = 0, netf = 0, ncf = 0;
  CVodeGetNumSteps(w->mem, &ns);
  CVodeGetNumRhsEvals(w->mem, &nf);
  CVodeGetNumJacEvals(w->mem, &nj);
  CVodeGetNumErrTestFails(w->mem, &netf);
  CVodeGetNumNonlinSolvConvFails(w->mem, &ncf);
  st->steps += ns;
  st->rejected += netf + ncf;
  o->nf += nf;
  o->nj += nj;
  if (flag < 0) {
    if (flag == CV_TOO_MUCH_WORK)
      return bfb_fail(c, BFBCHEM_EMAXSTEPS, "CVODE: more than %ld steps (t = %g of %g s)", c->max_steps, tret, tend);
    return BFBCHEM_ECVODE; /* message set by cv_err */
  }
  for (int i = 0; i < o->dim; ++i) y[i] = yy[i];
  return BFBCHEM_SUCCESS;
}
#else
void bfb_cvode_free(bfbchem_t *c) { (void)c; }
int bfbchem_cvode_available(void) { return 0; }
#endif

int bfb_integrate(bfbchem_t *c, const double n0[BFBCHEM_NSP], double *T, double p_Pa, double sigma,
                  double t_s, int adiabatic, double xi[2], bfbchem_stats_t *st) {
  ode_t o;
  memset(&o, 0, sizeof o);
  o.c = c;
  double N0 = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) N0 += (o.n0[i] = n0[i]);
  o.P_bar = p_Pa / BFB_PA_PER_BAR;
  o.sigma = sigma;
  o.T_fixed = *T;
  o.adiabatic = adiabatic != 0;
  o.dim = adiabatic ? 3 : 2;
  o.ptol = 1e-14 * N0; /* independent of atol: the output clip must stay below 1e-12 */
  o.rtol = c->rtol;
  o.atol = c->atol;
  o.N0 = N0;
  bfb_tfun(c, *T, &o.tf);
  double y[3] = {0.0, 0.0, *T};
  int rc = BFBCHEM_SUCCESS;
  if (t_s > 0.0 && sigma > 0.0) {
    if (c->backend == BFBCHEM_CVODE) {
#ifdef BFBCHEM_HAVE_CVODE
      rc = cvode_integrate(c, &o, y, t_s, st, N0);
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
  for (int i = 0; i < 3; ++i)
    if (!isfinite(y[i])) return bfb_fail(c, BFBCHEM_ECONV, "integrator produced a non-finite state");
  if (adiabatic) {
    /* Energy is conserved exactly, like the elements: the final T is the one at which the
     * final composition has the initial enthalpy, sum n_i h_i(T) = H0 (Newton from the
     * integrated T, which agrees with it to the tolerance). */
    double H0 = 0.0, n[BFBCHEM_NSP], Tn = y[2];
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      double hRT;
      bfb_nasa(c, i, *T, NULL, &hRT, NULL, NULL);
      H0 += n0[i] * hRT * *T;
      double v = n0[i] + bfb_nu[i][0] * y[0] + bfb_nu[i][1] * y[1];
      n[i] = v > 0.0 ? v : 0.0;
    }
    int ok = 0;
    for (int it = 0; it < 50 && isfinite(Tn); ++it) {
      double H = 0.0, Cp = 0.0;
      for (int i = 0; i < BFBCHEM_NSP; ++i) {
        double cpR, hRT;
        bfb_nasa(c, i, Tn, &cpR, &hRT, NULL, NULL);
        H += n[i] * hRT * Tn;
        Cp += n[i] * cpR;
      }
      double dT = -(H - H0) / Cp;
      Tn += dT;
      if (Tn < 0.5 * c->Tmin) Tn = 0.5 * c->Tmin;
      if (fabs(dT) < 1e-12 * Tn) { ok = 1; break; }
    }
    if (!ok || Tn < c->Tmin || Tn > c->Tmax)
      return bfb_fail(c, BFBCHEM_ERANGE, "adiabatic temperature %g K left the data range [%g, %g] K", Tn, c->Tmin, c->Tmax);
    *T = Tn;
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

int bfbchem_cell_advance(bfbchem_t *c, double *T_K, double p_Pa, double Y[BFBCHEM_NSP], double cat_kg_m3,
                         double dt_s, int adiabatic, bfbchem_stats_t *stats) {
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
  if ((rc = bfb_integrate(c, n0, &T, p_Pa, cat_kg_m3 / rho, dt_s, adiabatic, xi, st))) return rc;
  double n[BFBCHEM_NSP], Yn[BFBCHEM_NSP], m = 0.0;
  final_amounts(n0, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) m += n[i] * c->M[i];
  for (int i = 0; i < BFBCHEM_NSP; ++i) Yn[i] = n[i] * c->M[i] / m;
  st->element_err = element_change(c, Y, Yn);
  memcpy(Y, Yn, sizeof Yn);
  *T_K = T;
  return BFBCHEM_SUCCESS;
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
  if ((rc = bfb_integrate(c, n0, &T, p_Pa, cat_kg_per_kg, t_s, adiabatic, xi, st))) return rc;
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
  if ((rc = bfb_integrate(c, X, &T, p_Pa, 1.0, W_over_F, 0, xi, st))) return rc;
  final_amounts(X, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += n[i];
  bfbchem_X_to_Y(c, X, Y0);
  for (int i = 0; i < BFBCHEM_NSP; ++i) X[i] = n[i] / N;
  bfbchem_X_to_Y(c, X, Y1);
  st->element_err = element_change(c, Y0, Y1);
  return BFBCHEM_SUCCESS;
}
