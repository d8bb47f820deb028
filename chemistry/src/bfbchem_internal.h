/* Internal definitions of libbfbchem: the object layout and helpers shared by the
 * source files. Not installed; users see only include/bfbchem.h. */
#ifndef BFBCHEM_INTERNAL_H
#define BFBCHEM_INTERNAL_H

#include "bfbchem.h"
#include <stddef.h>

#define BFB_R_J_MOLK 8.31446261815324 /* molar gas constant, J/(mol K) (CODATA 2018, exact) */
#define BFB_KB_J_K 1.380649e-23       /* Boltzmann constant, J/K (SI 2019, exact) */
#define BFB_NA_1_MOL 6.02214076e23    /* Avogadro constant, 1/mol (SI 2019, exact) */
#define BFB_PATM_PA 101325.0          /* NASA-7 / GRI-Mech standard-state pressure, Pa */
#define BFB_PA_PER_BAR 1.0e5          /* the kinetics use bar (Eqs. (16)-(23)) */
#ifndef M_PI
#define M_PI 3.14159265358979323846   /* strict C11 headers do not define it */
#endif

/* Mechanism temperature functions, order of the keywords in the mechanism file. */
enum { MF_kMETH = 0, MF_kWGS, MF_KMETH, MF_KWGS, MF_KC, MF_KOH, MF_N };

/* Stoichiometric matrix nu[species][reaction] of R1: CO + 3 H2 <-> CH4 + H2O and
 * R2: CO + H2O <-> CO2 + H2 (paper, (R1)-(R2)). Defined here, static, so that the compiler
 * folds the constants into the integrator's inner loops. */
static const double bfb_nu[BFBCHEM_NSP][BFBCHEM_NRX] = {
    {-1.0, -1.0}, /* CO  */
    {-3.0, +1.0}, /* H2  */
    {+1.0, 0.0},  /* CH4 */
    {+1.0, -1.0}, /* H2O */
    {0.0, +1.0},  /* CO2 */
    {0.0, 0.0},   /* Ar  */
};
static const double bfb_dnu[BFBCHEM_NRX] = {-2.0, 0.0}; /* sum over species of nu */

struct bfb_cvode; /* CVODE work space (integrate_cvode.c), one per state dimension */
#define BFB_CVODE_SLOTS 3 /* state dimensions 2 (isothermal), 3 (adiabatic), 4 (coupled) */

struct bfbchem_s {
  char *errmsg; /* the last failure's message (allocated, NULL: none) */
  /* NASA 7-coefficient polynomials from therm.dat: [0] low range, [1] high range. */
  double nasa[BFBCHEM_NSP][2][7];
  double T_lo[BFBCHEM_NSP], T_mid[BFBCHEM_NSP], T_hi[BFBCHEM_NSP];
  int elem[BFBCHEM_NSP][BFBCHEM_NEL]; /* atoms of C, H, O, Ar per molecule */
  double M[BFBCHEM_NSP];              /* molar masses, kg/mol */
  double Tmin, Tmax;                  /* common validity range, K */
  /* Lennard-Jones / Stockmayer data from tran.dat. */
  int geom[BFBCHEM_NSP];
  double eps_k[BFBCHEM_NSP], sigma_A[BFBCHEM_NSP], dipole_D[BFBCHEM_NSP];
  double polar_A3[BFBCHEM_NSP], zrot[BFBCHEM_NSP];
  /* Wilke's constant factors of each pair (bfb_transport_prepare): (M_j/M_i)^(1/4) and
   * sqrt(8 (1 + M_i/M_j)), so that a mixture's viscosity takes no pow per pair. */
  double wilke_m25[BFBCHEM_NSP][BFBCHEM_NSP], wilke_root[BFBCHEM_NSP][BFBCHEM_NSP];
  /* Mechanism: X(T) = A exp[E/(R T_ref) (1 - T_ref/T)], Eqs. (18)-(23). */
  double T_ref;
  double A[MF_N], E[MF_N];
  int eq_from_thermo; /* 1: K_METH, K_WGS from Gibbs energies; 0: Eqs. (20)-(21) */
  double p_eps_bar;   /* regularisation pressure of the p -> 0 limit */
  /* Integrator settings. */
  bfbchem_backend_t backend;
  bfbchem_rosenbrock_t ros_method;
  double rtol, atol;
  long max_steps;
  struct bfb_cvode *cv[BFB_CVODE_SLOTS]; /* index: number of states - 2 */
};

/* Error helper: formats into chem->errmsg (and the global create message if chem NULL). */
int bfb_fail(bfbchem_t *chem, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Moves chem's message to the global one of a failed bfbchem_create. */
void bfb_set_create_error(bfbchem_t *chem);

/* Parsers (parse.c). */
int bfb_read_therm(bfbchem_t *c, const char *path);
int bfb_read_tran(bfbchem_t *c, const char *path);
int bfb_read_mech(bfbchem_t *c, const char *path);

/* The species' constant transport factors, once the molar masses are known (thermo.c). */
void bfb_transport_prepare(bfbchem_t *c);

/* Thermo kernels without range checks (thermo.c): molar cp/R, h/(RT), s/R, d(cp/R)/dT. */
void bfb_nasa(const bfbchem_t *c, int k, double T, double *cp_R, double *h_RT, double *s_R,
              double *dcpR_dT);
/* ln K of R1 (K in bar^-2) and R2, and d lnK/dT, from the Gibbs energies. */
void bfb_lnK_thermo(const bfbchem_t *c, double T, double lnK[2], double dlnK_dT[2]);

/* Temperature-dependent factors of the rate law at one T: k_METH, k_WGS, K_C, K_OH and the
 * equilibrium constants with their log-derivatives. Computed once per T, so that an
 * isothermal integration evaluates the exponentials and the Gibbs energies only once. */
typedef struct {
  double T;
  double v[MF_N], dln[MF_N]; /* X(T) of Eqs. (18)-(23) and d ln X / dT */
  double K[2], dlnK[2];      /* K_METH [bar^-2], K_WGS [-] used by the driving forces */
  double iK[2];              /* 1/K */
} bfb_tfun_t;
void bfb_tfun(const bfbchem_t *c, double T, bfb_tfun_t *tf);

/* Kinetic kernel (kinetics.c): partial pressures p_bar[6] (negative entries count as 0).
 * Outputs may be NULL. drdp is [reaction][species] in mol/(s kg_cat bar). */
void bfb_rates_tf(const bfbchem_t *c, const bfb_tfun_t *tf, const double p_bar[BFBCHEM_NSP],
                  double r[2], double rfwd[2], double drdp[2][BFBCHEM_NSP], double drdT[2]);
void bfb_rates_kernel(const bfbchem_t *c, double T, const double p_bar[BFBCHEM_NSP],
                      double r[2], double rfwd[2], double drdp[2][BFBCHEM_NSP], double drdT[2]);

/* The catalyst a gas exchanges heat with during an integration, per unit basis:
 * conductance sum h A [W/K], heat capacity m c [J/K], temperature [K] (in/out). */
typedef struct {
  double G_W_K, C_J_K, T_K;
} bfb_catalyst_heat_t;

/* Extent-space integrator core (integrate.c): amounts n0 (mol per unit basis), catalyst
 * per unit basis sigma [kg_cat per basis], time t_s; extents xi (out), T (in/out).
 * adiabatic: the gas temperature evolves; cat (adiabatic only; NULL or G = 0: none): the
 * gas also exchanges heat with the catalyst, whose temperature evolves too. */
int bfb_integrate(bfbchem_t *c, const double n0[BFBCHEM_NSP], double *T, double p_Pa,
                  double sigma, double t_s, int adiabatic, bfb_catalyst_heat_t *cat,
                  double xi[2], bfbchem_stats_t *st);
void bfb_cvode_free(bfbchem_t *c);

#endif
