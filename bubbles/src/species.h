/* bfbBubbles: the species fields of a case, named as its thermo names them.
 * Requested names (CO, H2, CH4, H2O, CO2, Ar) are matched case-insensitively against the
 * thermo's species list: chemkinToFoam writes argon as AR, so Ar finds the field AR. */
#ifndef BFB_SPECIES_H
#define BFB_SPECIES_H

#include <stddef.h>

#define BFB_SPECIES_NAME 32

/* The case's species list: the 'species' entry of the file that 'foamChemistryFile' in
 * constant/thermophysicalProperties names (<constant>, <case> and $FOAM_CASE expanded,
 * relative names from the case), else a 'species' entry of thermophysicalProperties.
 * Returns the number of names (0: no list), or -1 with err naming the file and line.
 * source (may be NULL) gets the file that holds the list, or thermophysicalProperties
 * when it has none (a single gas), or "" without that file. */
int bfb_case_species(const char *case_dir, char names[][BFB_SPECIES_NAME], int max, char *source,
                     size_t source_len, char *err, size_t errlen);

/* Index of name in names[0..n) ignoring case, or -1. */
int bfb_species_match(const char *name, const char names[][BFB_SPECIES_NAME], int n);

#endif
