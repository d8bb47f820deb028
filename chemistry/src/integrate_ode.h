/* The ODE of the extent-space integrator (integrate.c) and what its two backends share:
 * the Rosenbrock methods (integrate.c) and CVODE (integrate_cvode.c). Internal. */
#ifndef BFBCHEM_INTEGRATE_ODE_H
#define BFBCHEM_INTEGRATE_ODE_H

#include "bfbchem_internal.h"

/* States: the extents xi_1, xi_2 (mol per unit basis), then the gas temperature (adiabatic
 * and coupled), then the catalyst temperature (coupled). */
#define BFB_ODE_MAXDIM 4

typedef struct {
  const bfbchem_t *c;
  double n0[BFBCHEM_NSP];
  double P_bar;
  double sigma;
  double T_fixed;
  int adiabatic; /* the gas temperature is a state */
  /* Gas-catalyst heat exchange (coupled, dim 4): conductance G [W/K] and catalyst heat
   * capacity C_cat [J/K], both per unit basis; G = 0 without it. */
  double G_W_K, Ccat_J_K;
  int dim;
  double ptol; /* positivity tolerance on amounts */
  double rtol, atol, N0; /* error weights (bfb_ode_err_scales) */
  long nf, nj;
  bfb_tfun_t tf; /* T-dependent rate factors, fixed for an isothermal integration */
} ode_t;

/* f = dy/dt and (if J != NULL) J = df/dy, row-major dim x dim. */
void bfb_ode_eval(ode_t *o, const double *y, double *f, double *J);
/* The smallest species amount at extents y[0..1]. */
double bfb_ode_min_amount(const ode_t *o, const double *y);
/* Error weights of the states between y0 and y1 (sc[dim]). */
void bfb_ode_err_scales(const ode_t *o, const double *y0, const double *y1, double rtol,
                        double atol, double N0, double *sc);
/* The CVODE backend over [0, tend] from y (in/out). */
int bfb_cvode_integrate(bfbchem_t *c, ode_t *o, double *y, double tend, bfbchem_stats_t *st,
                        double N0);

#endif
