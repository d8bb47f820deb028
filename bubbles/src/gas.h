/* bfbBubbles: the gas of the correlations (Wen-Yu U_mf, hence Horio-Nonaka and Darton):
 * density and viscosity of the case's feed at its inlet temperature T0, from libbfbchem
 * (ideal-gas density; Chapman-Enskog viscosity with the rigorous first-order mixture rule). */
#ifndef BFB_GAS_H
#define BFB_GAS_H

#include <stddef.h>

#include "bfbchem.h"

/* Parses "CO=0.2,H2=0.6,Ar=0.2": any number of species of libbfbchem's list (names
 * case-insensitive), mole fractions >= 0 summing to 1 within 1e-6; species not named
 * are 0. X is in libbfbchem's order (enum bfbchem_species). 0, or -1 with err naming
 * the entry and the allowed species. */
int bfb_gas_parse_feed(const char *spec, double X[BFBCHEM_NSP], char *err, size_t errlen);

/* "CO 0.2, H2 0.6, Ar 0.2": the non-zero entries of X. */
void bfb_gas_format_feed(const double X[BFBCHEM_NSP], char *buf, size_t len);

/* rho_g (kg/m^3) and mu_g (Pa s) of mole fractions X at T (K) and p (Pa), by
 * bfbchem_mixture_props with the shipped data. 0, or -1 with err from libbfbchem. */
int bfb_gas_props(double T_K, double p_Pa, const double X[BFBCHEM_NSP], double *rho_kg_m3,
                  double *mu_Pa_s, char *err, size_t errlen);

#endif
