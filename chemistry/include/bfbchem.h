/*
 * bfbchem.h -- public C11 API of libbfbchem, the thermochemistry of the reacting
 * bubbling fluidized bed (catalytic CO methanation, Kong et al., Eqs. (16)-(23)).
 *
 * Style follows SUNDIALS: an opaque object (bfbchem_t) holds data and work space,
 * every function returns an int code (BFBCHEM_SUCCESS = 0, negative on failure),
 * bfbchem_strerror() names a code and bfbchem_last_error() gives the detailed
 * message of the last failure on that object (file, line and keyword for parse
 * errors). One object per thread: the integrators use the object's work space.
 *
 * Units are SI unless a name or comment says otherwise.  The kinetics use partial
 * pressures in bar internally, as the paper does; the API takes pressures in Pa.
 * Species order is fixed (enum bfbchem_species): CO, H2, CH4, H2O, CO2, AR.
 */
#ifndef BFBCHEM_H
#define BFBCHEM_H

#include <stddef.h> /* size_t */

#ifdef __cplusplus
extern "C" {
#endif

/* ---- return codes ------------------------------------------------------- */
#define BFBCHEM_SUCCESS      0
#define BFBCHEM_ENOMEM     (-1)  /* allocation failed */
#define BFBCHEM_EIO        (-2)  /* a data file cannot be opened or read */
#define BFBCHEM_EPARSE     (-3)  /* a data file is malformed (see bfbchem_last_error) */
#define BFBCHEM_EDATA      (-4)  /* a required species or keyword is missing in the data */
#define BFBCHEM_EARG       (-5)  /* bad argument (NULL, non-finite, out of domain) */
#define BFBCHEM_ERANGE     (-6)  /* T or p outside the range of the data */
#define BFBCHEM_ECOMP      (-7)  /* composition: negative entry or sum != 1 (beyond 1e-6) */
#define BFBCHEM_ESPECIES   (-8)  /* unknown species name */
#define BFBCHEM_ECONV      (-9)  /* an iteration did not converge */
#define BFBCHEM_EMAXSTEPS (-10)  /* the integrator exceeded its step limit */
#define BFBCHEM_ECVODE    (-11)  /* CVODE reported a failure */
#define BFBCHEM_ENOBACKEND (-12) /* the requested integrator backend is not built in */

/* ---- sizes and indices -------------------------------------------------- */
#define BFBCHEM_NSP 6  /* gas species */
#define BFBCHEM_NRX 2  /* catalytic reactions R1 (methanation), R2 (water-gas shift) */
#define BFBCHEM_NEL 4  /* elements C, H, O, Ar */

enum bfbchem_species { BFBCHEM_CO = 0, BFBCHEM_H2, BFBCHEM_CH4, BFBCHEM_H2O, BFBCHEM_CO2, BFBCHEM_AR };
enum bfbchem_reaction { BFBCHEM_R_METH = 0, BFBCHEM_R_WGS = 1 };

/* Integrator backends, selectable at run time (bfbchem_set_backend). */
typedef enum {
  BFBCHEM_ROSENBROCK = 0, /* RODAS4/RODAS3 Rosenbrock method, analytic Jacobian, adaptive substeps */
  BFBCHEM_CVODE = 1       /* SUNDIALS CVODE, BDF + dense direct solver, analytic Jacobian */
} bfbchem_backend_t;

/* Rosenbrock tableau of the BFBCHEM_ROSENBROCK backend (bfbchem_set_rosenbrock). */
typedef enum {
  BFBCHEM_RODAS4 = 0, /* order 4(3), 6 stages (default) */
  BFBCHEM_RODAS3 = 1  /* order 3(2), 4 stages */
} bfbchem_rosenbrock_t;

typedef struct bfbchem_s bfbchem_t;

/* Mixture properties at (T, p, X) (bfbchem_mixture_props). */
typedef struct {
  double M_kg_mol;            /* mean molar mass */
  double rho_kg_m3;           /* ideal-gas density */
  double cp_J_kgK;            /* isobaric specific heat */
  double h_J_kg;              /* specific enthalpy incl. formation (NASA-7 absolute) */
  double hs_J_kg;             /* sensible specific enthalpy, h(T) - h(298.15 K) */
  double s_J_kgK;             /* specific entropy of the ideal mixture at p */
  double g_J_kg;              /* specific Gibbs energy h - T s */
  double mu_Pa_s;             /* viscosity: Chapman-Enskog, rigorous first-order mixture rule */
  double mu_wilke_Pa_s;       /* viscosity: Chapman-Enskog species + Wilke's mixing rule */
  double lambda_W_mK;         /* thermal conductivity: modified Eucken + Mason-Saxena */
  double D_m2_s[BFBCHEM_NSP]; /* mixture-averaged diffusion coefficients */
} bfbchem_props_t;

/* Work counters of one integration (bfbchem_cell_advance, batch, pfr). */
typedef struct {
  long steps;         /* accepted internal steps */
  long rejected;      /* rejected steps (error test or positivity) */
  long rhs_evals;     /* source-term evaluations */
  long jac_evals;     /* Jacobian evaluations */
  int skipped;        /* 1: no catalyst, nothing was done */
  double element_err; /* max relative change of the element mass fractions C, H, O, Ar */
} bfbchem_stats_t;

/* ---- life cycle ---------------------------------------------------------- */
/* Reads CHEMKIN therm.dat / tran.dat and the mechanism file. Any path may be NULL:
 * then the shipped file of that name in the data folder is used (environment
 * BFBCHEM_DATA_DIR, else the folder compiled in). On failure *out is NULL and the
 * detailed message is returned by bfbchem_last_error(NULL). */
int bfbchem_create(bfbchem_t **out, const char *therm_path, const char *tran_path,
                   const char *mech_path);
void bfbchem_free(bfbchem_t *chem);
/* Which file the last failed bfbchem_create could not read or parse: 0 therm, 1 tran,
 * 2 mechanism; -1 when none was at fault (out of memory) or the last create succeeded.
 * For a caller that names the option or setting that chose the file. */
int bfbchem_create_failed_file(void);
const char *bfbchem_strerror(int code);
/* Detailed message of the last failure on chem (or of the last failed create if NULL). */
const char *bfbchem_last_error(const bfbchem_t *chem);
const char *bfbchem_data_dir(void);

/* ---- species, data range, compositions ---------------------------------- */
const char *bfbchem_species_name(int k); /* "CO","H2","CH4","H2O","CO2","Ar" */
/* Case-insensitive lookup; returns the index or BFBCHEM_ESPECIES. */
int bfbchem_species_index(const char *name);
double bfbchem_molar_mass(const bfbchem_t *chem, int k); /* kg/mol, from the element fields */
/* A composition "CO=0.2,H2=0.6,Ar=0.2" of any length (entries split by commas or blanks,
 * species in any case, each at most once, fractions >= 0 summing to 1 within 1e-6) -> x[NSP],
 * the species not named 0.  BFBCHEM_EARG with the reason in msg (for example "species 'CO'
 * given twice") otherwise; the caller names its option.  A msg of BFBCHEM_MSG_LEN holds
 * every reason whole: an entry longer than 48 characters is quoted by its first 40 and its
 * length. */
#define BFBCHEM_MSG_LEN 256
int bfbchem_parse_composition(const char *text, double x[BFBCHEM_NSP], char *msg, size_t msg_len);
/* Validity range of the thermo data for all species, and the accepted pressure range. */
void bfbchem_T_range(const bfbchem_t *chem, double *Tmin_K, double *Tmax_K);
void bfbchem_p_range(double *pmin_Pa, double *pmax_Pa);
/* Checks T and p against the ranges: BFBCHEM_ERANGE with a message otherwise. */
int bfbchem_check_Tp(bfbchem_t *chem, double T_K, double p_Pa);
/* Checks a fraction vector: finite, >= 0, sum within 1e-6 of 1. */
int bfbchem_check_fractions(bfbchem_t *chem, const double f[BFBCHEM_NSP]);
int bfbchem_X_to_Y(const bfbchem_t *chem, const double X[BFBCHEM_NSP], double Y[BFBCHEM_NSP]);
int bfbchem_Y_to_X(const bfbchem_t *chem, const double Y[BFBCHEM_NSP], double X[BFBCHEM_NSP]);
/* Element mass fractions (C, H, O, Ar) of a mass-fraction vector. */
void bfbchem_element_mass_fractions(const bfbchem_t *chem, const double Y[BFBCHEM_NSP],
                                    double Z[BFBCHEM_NEL]);

/* ---- thermodynamics and transport -------------------------------------- */
/* Pure species, 1 atm standard state, molar: cp0 [J/(mol K)], h0 [J/mol] (incl. formation),
 * s0 [J/(mol K)]. Any output pointer may be NULL. */
int bfbchem_species_thermo(bfbchem_t *chem, int k, double T_K, double *cp_J_molK,
                           double *h_J_mol, double *s_J_molK);
/* Pure-species viscosity [Pa s] and conductivity [W/(m K)] at T. */
int bfbchem_species_transport(bfbchem_t *chem, int k, double T_K, double *mu_Pa_s,
                              double *lambda_W_mK);
/* Binary diffusion coefficient D_jk [m^2/s] at T, p. */
int bfbchem_binary_diffusion(bfbchem_t *chem, int j, int k, double T_K, double p_Pa,
                             double *D_m2_s);
int bfbchem_mixture_props(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                          bfbchem_props_t *props);

/* ---- kinetics, Eqs. (16)-(23) ------------------------------------------- */
/* Net rates r[R] [mol/(s kg_cat)] at T, p and mole fractions X (X need not be normalised
 * exactly; negative entries are treated as 0). rfwd (may be NULL): the forward terms
 * alone (numerator without the reverse part), for relative-equilibrium checks. */
int bfbchem_rates(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                  double r_mol_skg[BFBCHEM_NRX], double rfwd_mol_skg[BFBCHEM_NRX]);
/* Analytic derivatives of the rates w.r.t. the mole fractions, each X_k varied alone at
 * fixed p (so p_k = X_k p), and w.r.t. T. drdX is row-major [reaction][species]. */
int bfbchem_rates_jacobian(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                           double r_mol_skg[BFBCHEM_NRX],
                           double drdX[BFBCHEM_NRX * BFBCHEM_NSP], double drdT[BFBCHEM_NRX]);
/* Species net production w[k] = sum_R nu[k][R] r[R] [mol/(s kg_cat)], and its Jacobian
 * dwdX (row-major [k][j]) and dwdT; the Jacobian pointers may be NULL. */
int bfbchem_source(bfbchem_t *chem, double T_K, double p_Pa, const double X[BFBCHEM_NSP],
                   double w_mol_skg[BFBCHEM_NSP], double dwdX[BFBCHEM_NSP * BFBCHEM_NSP],
                   double dwdT[BFBCHEM_NSP]);
/* Equilibrium constants of R1 [bar^-2] and R2 [-]: from the mechanism (Eqs. (20)-(21))
 * and from the Gibbs energies of therm.dat. Either pointer may be NULL. */
int bfbchem_Keq(bfbchem_t *chem, double T_K, double K_mech[BFBCHEM_NRX],
                double K_thermo[BFBCHEM_NRX]);
/* Reaction enthalpies dH_R(T) [J/mol] from therm.dat. */
int bfbchem_reaction_enthalpy(bfbchem_t *chem, double T_K, double dH_J_mol[BFBCHEM_NRX]);
/* Mechanism parameters by keyword ("T_ref", "p_eps", "k_METH.A", "k_METH.E", ...).
 * Setting T_ref changes the reference temperature of all six functions. */
int bfbchem_get_param(const bfbchem_t *chem, const char *name, double *value);
int bfbchem_set_param(bfbchem_t *chem, const char *name, double value);

/* ---- cell integrator ---------------------------------------------------- */
int bfbchem_set_backend(bfbchem_t *chem, bfbchem_backend_t backend);
bfbchem_backend_t bfbchem_get_backend(const bfbchem_t *chem);
int bfbchem_set_rosenbrock(bfbchem_t *chem, bfbchem_rosenbrock_t method);
int bfbchem_cvode_available(void);
/* Error control of both backends (defaults rtol 1e-6, atol 1e-12): the local error of the
 * reaction extents -- the composition change integrated over the call, i.e. the CFD source
 * term -- is kept below atol N + rtol max(|xi_1|, |xi_2|), with N the total amount and atol
 * in mole-fraction units; T (adiabatic) below rtol |T| + atol 1000 K. Positivity is enforced
 * separately (steps that would make an amount negative are cut). */
int bfbchem_set_tolerances(bfbchem_t *chem, double rtol, double atol);
/* Maximum internal steps per call (default 100000). */
int bfbchem_set_max_steps(bfbchem_t *chem, long max_steps);
/* Advances one CFD cell over dt_s at constant p: mass fractions Y (in/out) and, when
 * adiabatic != 0, temperature *T_K (in/out; otherwise T is held).
 * cat_kg_m3 = catalyst mass per unit volume of gas [kg_cat/m^3], i.e. m_cat/(eps_g V_cell)
 * for a CFD cell. The catalyst-to-gas mass ratio cat_kg_m3/rho_g is frozen at its start
 * value for the step (operator splitting: the flow solver moves the gas mass).
 * cat_kg_m3 <= 0 returns at once (stats->skipped = 1). stats may be NULL.
 * Result: Y >= 0, element mass fractions conserved to round-off (integration is in
 * reaction-extent space); when adiabatic, the final T is solved from the conservation of
 * the mixture enthalpy, so energy is conserved to round-off as well. */
int bfbchem_cell_advance(bfbchem_t *chem, double *T_K, double p_Pa, double Y[BFBCHEM_NSP],
                         double cat_kg_m3, double dt_s, int adiabatic, bfbchem_stats_t *stats);

/* As bfbchem_cell_advance with the gas temperature evolving (adiabatic), while the gas also
 * exchanges heat with the catalyst it flows through: in a dense bed cell the catalyst holds
 * thousands of times the gas's heat capacity and takes the heat of reaction from it within
 * microseconds, so the gas alone would heat by several K over one CFD step.
 *   cat_cp_J_m3K       catalyst heat capacity per unit volume of gas,
 *                      m_cat c_cat/(eps_g V_cell) [J/(m^3 K)]
 *   conductance_W_m3K  gas-catalyst heat transfer coefficient per unit volume of gas,
 *                      sum_i h_i A_i/(eps_g V_cell) [W/(m^3 K)]
 *   *T_cat_K           the catalyst's (lumped) temperature, in/out
 * Both ratios to the gas mass are frozen for the step, like cat_kg_m3. conductance 0 is
 * bfbchem_cell_advance adiabatic (T_cat unchanged); conductance > 0 needs cat_cp > 0.
 * The gas's enthalpy plus the catalyst's heat is conserved to round-off. */
int bfbchem_cell_advance_coupled(bfbchem_t *chem, double *T_K, double *T_cat_K, double p_Pa,
                                 double Y[BFBCHEM_NSP], double cat_kg_m3, double cat_cp_J_m3K,
                                 double conductance_W_m3K, double dt_s, bfbchem_stats_t *stats);

/* ---- equilibrium (Gibbs-energy minimisation in reaction-extent space) ---- */
/* At fixed T and p: X0 (mole fractions) -> Xeq. */
int bfbchem_equilibrate_TP(bfbchem_t *chem, double T_K, double p_Pa, const double X0[BFBCHEM_NSP],
                           double Xeq[BFBCHEM_NSP]);
/* At fixed h and p (adiabatic): the enthalpy of (T0, X0) is kept; returns T_eq and Xeq. */
int bfbchem_equilibrate_HP(bfbchem_t *chem, double T0_K, double p_Pa, const double X0[BFBCHEM_NSP],
                           double *Teq_K, double Xeq[BFBCHEM_NSP]);

/* ---- 0-D reactors ------------------------------------------------------- */
/* Closed batch at constant p with catalyst loading cat_kg_per_kg [kg_cat/kg_gas] over t_s.
 * X (in/out) mole fractions, *T_K in/out (held when adiabatic == 0). */
int bfbchem_batch(bfbchem_t *chem, double *T_K, double p_Pa, double X[BFBCHEM_NSP],
                  double cat_kg_per_kg, double t_s, int adiabatic, bfbchem_stats_t *stats);
/* Isothermal catalytic plug-flow reactor: X (in: feed, out: outlet) after a catalyst
 * mass per molar feed flow W_over_F [kg_cat s/mol]. */
int bfbchem_pfr(bfbchem_t *chem, double T_K, double p_Pa, double X[BFBCHEM_NSP],
                double W_over_F_kgs_mol, bfbchem_stats_t *stats);

#ifdef __cplusplus
}
#endif
#endif /* BFBCHEM_H */
