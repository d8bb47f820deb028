/* bfbChem: command-line front end of libbfbchem.
 *
 *   bfbChem equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 [--adiabatic]
 *   bfbChem rates       -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2
 *   bfbChem pfr         -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 --W-over-F 50
 *   bfbChem transport   -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 [--foam]
 *   bfbChem sutherland  [--Tmin 300] [--Tmax 1000]
 *
 * "transport" prints the mixture's M, rho, c_p, mu (rigorous Chapman-Enskog), kappa and
 * Pr = mu c_p / kappa; --foam prints them instead as the entries of an OpenFOAM
 * "mixture" dictionary of thermoType { transport const; thermo hConst; }, so that a case
 * with one constant-property gas takes it from libbfbchem rather than typed by hand.
 * "sutherland" prints, as an OpenFOAM dictionary for chemkinToFoam, Sutherland coefficients
 * mu = As sqrt(T) / (1 + Ts/T) fitted to libbfbchem's Chapman-Enskog viscosities, so that
 * the OpenFOAM side uses the same gas viscosity (see data/chem.inp).
 *
 * -Y gives mass fractions instead of -X mole fractions; --json prints the same pairs as one
 * JSON object; --output FILE writes FILE (through a temporary file and a rename) instead of
 * standard output; --data DIR, --therm/--tran/--mech FILE choose the data (every mode,
 * sutherland included). Output: one "name value" pair per line; mole fractions are named
 * after the species, rates are r_METH, r_WGS and the species sources omega_<species>, all
 * in mol/(s kg_cat). Arguments of any length are read whole; each option is given at most
 * once. Errors go to stderr, naming the option and its allowed values, with a non-zero
 * exit status (2: usage/input, 3: data or output file, 4: numerics, also for a result that
 * is not finite). The command line itself is bfbchem_cli.h's, also run by the fuzz target.
 */
#include "bfbchem_cli.h"

int main(int argc, char **argv) { return bfbcli_main(argc, argv, stdout, stderr); }
