/* The CVODE backend of the extent-space integrator (SUNDIALS: variable-order BDF, Newton
 * with the dense direct solver and the analytic Jacobian of integrate.c's ODE, CVodeReInit
 * per call), and its positivity projection. */
#include "integrate_ode.h"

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
  bfb_ode_eval(o, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), NULL);
  return 0;
}

/* CVODE error weights: the Rosenbrock weights at the current state (err_scales). */
static int cv_ewt(N_Vector y, N_Vector ewt, void *ud) {
  ode_t *o = ud;
  double *yy = N_VGetArrayPointer(y), *w = N_VGetArrayPointer(ewt), sc[BFB_ODE_MAXDIM];
  bfb_ode_err_scales(o, yy, yy, o->rtol, o->atol, o->N0, sc);
  for (int j = 0; j < o->dim; ++j) w[j] = 1.0 / sc[j];
  return 0;
}

static int cv_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix Jm, void *ud, N_Vector t1,
                  N_Vector t2, N_Vector t3) {
  (void)t; (void)fy; (void)t1; (void)t2; (void)t3;
  ode_t *o = ud;
  double f[BFB_ODE_MAXDIM], J[BFB_ODE_MAXDIM * BFB_ODE_MAXDIM];
  bfb_ode_eval(o, N_VGetArrayPointer(y), f, J);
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
  for (int i = 0; i < BFB_CVODE_SLOTS; ++i) {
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
  if (bfb_ode_min_amount(o, y) >= -o->ptol) return;
  double best[2] = {0.0, 0.0}, bestd = 1e300; /* xi = 0 (the start) is always feasible */
  if (bfb_ode_min_amount(o, best) >= -o->ptol) bestd = y[0] * y[0] + y[1] * y[1];
  for (int a = 0; a < BFBCHEM_NSP - 1; ++a) {
    const double *va = bfb_nu[a];
    double na = o->n0[a] + va[0] * y[0] + va[1] * y[1], vv = va[0] * va[0] + va[1] * va[1];
    double cand[2] = {y[0] - na / vv * va[0], y[1] - na / vv * va[1]}; /* onto line a */
    double d = (cand[0] - y[0]) * (cand[0] - y[0]) + (cand[1] - y[1]) * (cand[1] - y[1]);
    if (d < bestd && bfb_ode_min_amount(o, cand) >= -o->ptol) { bestd = d; best[0] = cand[0]; best[1] = cand[1]; }
    for (int b = a + 1; b < BFBCHEM_NSP - 1; ++b) { /* vertex a-b */
      const double *vb = bfb_nu[b];
      double det = va[0] * vb[1] - va[1] * vb[0];
      if (fabs(det) < 1e-12) continue;
      double v[2] = {(-o->n0[a] * vb[1] + o->n0[b] * va[1]) / det, (-o->n0[b] * va[0] + o->n0[a] * vb[0]) / det};
      d = (v[0] - y[0]) * (v[0] - y[0]) + (v[1] - y[1]) * (v[1] - y[1]);
      if (d < bestd && bfb_ode_min_amount(o, v) >= -o->ptol) { bestd = d; best[0] = v[0]; best[1] = v[1]; }
    }
  }
  y[0] = best[0];
  y[1] = best[1];
}

/* A projection that moves the result by more than ~10 tolerances means CVODE left the
 * feasible set far (loose tolerances on a stiff, nonlinear cell): the call is repeated with
 * rtol and atol 100x tighter, at most twice. */
int bfb_cvode_integrate(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st, double N0) {
  double y0[BFB_ODE_MAXDIM] = {0};
  memcpy(y0, y, sizeof(double) * (size_t)o->dim);
  const double rt0 = c->rtol, at0 = c->atol;
  int rc = BFBCHEM_SUCCESS;
  for (int attempt = 0; attempt < 3; ++attempt) {
    double yt[BFB_ODE_MAXDIM];
    memcpy(yt, y0, sizeof yt);
    rc = cvode_run(c, o, yt, tend, st, N0);
    if (rc) break;
    double yp[BFB_ODE_MAXDIM];
    memcpy(yp, yt, sizeof yp);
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
  const int slot = o->dim - 2; /* one work space per state dimension */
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

