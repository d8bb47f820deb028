/* bfbCellChemistry.h -- the per-cell work of the catalyticMethanation fvOption, in C11:
 * one CFD cell's catalytic methanation (Kong et al., Eqs. (16)-(23), via libbfbchem)
 * over one flow time step, turned into the explicit species sources of the flow solver.
 *
 * Two gases meet here: the flow solver's (its own molar masses W_i, e.g. OpenFOAM's from
 * chemkinToFoam, which differ from libbfbchem's IUPAC ones by ~2e-5 relative) and
 * libbfbchem's.  The cell's MOLE fractions are handed over and the two reaction extents
 * come back (the composition change is nu . xi, exactly, in any set of molar masses):
 * the sources are built from the extents with the solver's W_i, so that in the solver's
 * own data the elements C, H, O, Ar and the mass are conserved to round-off, and a species
 * libbfbchem consumed completely ends at zero, not at -2e-5 of its start.
 *
 * Per cell (eps_g gas fraction, rho gas density, rho_p particle density):
 *   catalyst per unit gas volume      cat = rho_p (1 - eps_g)/eps_g     [kg_cat/m3_gas]
 *   its heat capacity (coupled)       c_p,cat cat                       [J/(m3_gas K)]
 *   gas-catalyst conductance (coupled) hA/eps_g, hA = sum_i h_i A_i/V_c [W/(m3_gas K)]
 *   extents over dt per mole of gas   zeta_R (R1 methanation, R2 water-gas shift)
 *   species source per TOTAL volume   S_i = eps_g rho N W_i sum_R nu_iR zeta_R / dt
 *                                          = eps_g rho (Y_i,new - Y_i)/dt   [kg/(m3 s)]
 *   mean reaction rates               R_R = eps_g rho N zeta_R / dt / 1000  [kmol/(m3 s)]
 * with N = sum_i Y_i/W_i the moles per kg of gas.  Species order is libbfbchem's
 * (CO, H2, CH4, H2O, CO2, AR).  SI units; W in kg/mol. */
#ifndef BFB_CELL_CHEMISTRY_H
#define BFB_CELL_CHEMISTRY_H

#include "bfbchem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A negative mass fraction below this is counted as "clipped" (it is clipped anyway). */
#define BFB_CELLCHEM_CLIP_REPORT 1e-8

/* The gas temperature inside the cell integration:
 *   FROZEN     held at the cell's T;
 *   ADIABATIC  the gas alone takes the heat of reaction;
 *   COUPLED    the gas takes it and exchanges heat with the cell's catalyst (its heat
 *              capacity and the particles' h A): in a dense cell the catalyst holds ~4000x
 *              the gas's heat capacity and relaxes the gas within microseconds, so the
 *              adiabatic gas overestimates the rates by percents over one CFD step and
 *              the frozen T underestimates them (chemistry/tests/test_cell_thermal.c). */
typedef enum {
  BFB_CELLCHEM_FROZEN = 0,
  BFB_CELLCHEM_ADIABATIC = 1,
  BFB_CELLCHEM_COUPLED = 2
} bfb_cellchem_temperature_t;

typedef struct {
  bfbchem_t *chem;                   /* integrator, not owned; one per thread */
  double W_kg_mol[BFBCHEM_NSP];      /* the flow solver's molar masses, libbfbchem order */
  double rho_p_kg_m3;                /* catalyst particle density */
  double min_solid_fraction;         /* cells with 1 - eps_g below this have no catalyst */
  bfb_cellchem_temperature_t temperature; /* the gas temperature inside the integration */
  double cp_p_J_kgK;                 /* catalyst specific heat (COUPLED), J/(kg K) */
  char msg[256];                     /* last failure: ours, or libbfbchem's last_error */
} bfb_cellchem_t;

/* Sums over the cells of one call of bfb_cellchem_cells. */
typedef struct {
  long cells;               /* cells integrated (catalyst present) */
  long steps;               /* accepted internal integrator steps */
  long rejected;            /* rejected internal steps */
  long clipped;             /* cells with a mass fraction below -BFB_CELLCHEM_CLIP_REPORT */
  double max_element_err;   /* libbfbchem's element check, max over the cells */
} bfb_cellchem_totals_t;

/* Sets up cc.  Checks every W_kg_mol against libbfbchem's molar mass of the same species
 * (within 1e-3 relative: catches a species mapped onto the wrong one), rho_p > 0,
 * 0 <= min_solid_fraction < 1 and, for COUPLED, cp_p > 0 (ignored otherwise).
 * BFBCHEM_EARG otherwise (message in cc->msg). */
int bfb_cellchem_init(bfb_cellchem_t *cc, bfbchem_t *chem, const double W_kg_mol[BFBCHEM_NSP],
                      double rho_p_kg_m3, double min_solid_fraction,
                      bfb_cellchem_temperature_t temperature, double cp_p_J_kgK);

/* Copies Y into y with negative entries set to 0, renormalised to sum 1 (libbfbchem
 * rejects negative fractions; transport leaves small undershoots).  Returns 1 when an
 * entry was below -BFB_CELLCHEM_CLIP_REPORT, 0 otherwise, or BFBCHEM_ECOMP when an entry
 * is not finite or nothing positive is left. */
int bfb_cellchem_normalise(const double Y[BFBCHEM_NSP], double y[BFBCHEM_NSP]);

/* One cell over dt_s at T_K, p_Pa and mass fractions Y (left unchanged).  Writes the
 * species sources S [kg/(m3 s)] and the step-mean rates R [kmol/(m3 s)] (both per total
 * cell volume), and libbfbchem's work counters to st (may be NULL).  Cells with
 * 1 - eps < min_solid_fraction return zeros at once (st->skipped = 1); eps must lie in
 * (0, 1], rho and dt must be positive.  COUPLED only: T_cat_K, the cell's catalyst
 * temperature, and hA_W_m3K, the particles' sum h_i A_i per total cell volume [W/(m3 K)]
 * (0: no exchange, the adiabatic gas).  *clipped (may be NULL) as bfb_cellchem_normalise.
 * Returns BFBCHEM_SUCCESS or a libbfbchem code, the message in cc->msg. */
int bfb_cellchem_cell(bfb_cellchem_t *cc, double T_K, double p_Pa,
                      const double Y[BFBCHEM_NSP], double eps, double rho_kg_m3,
                      double T_cat_K, double hA_W_m3K, double dt_s,
                      double S_kg_m3s[BFBCHEM_NSP], double R_kmol_m3s[BFBCHEM_NRX],
                      bfbchem_stats_t *st, int *clipped);

/* n cells at once (arrays of n, Y and S of n x BFBCHEM_NSP, R of n x BFBCHEM_NRX, row per
 * cell; T_cat_K and hA_W_m3K may be NULL unless COUPLED).  Stops at the first failing cell:
 * returns its code and sets *failed (may be NULL) to its index; *failed = -1 on success.
 * tot (may be NULL) is overwritten. */
int bfb_cellchem_cells(bfb_cellchem_t *cc, long n, const double *T_K, const double *p_Pa,
                       const double *Y, const double *eps, const double *rho_kg_m3,
                       const double *T_cat_K, const double *hA_W_m3K, double dt_s,
                       double *S_kg_m3s, double *R_kmol_m3s, bfb_cellchem_totals_t *tot,
                       long *failed);

#ifdef __cplusplus
}
#endif
#endif /* BFB_CELL_CHEMISTRY_H */
