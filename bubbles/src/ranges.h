/* bfbBubbles: the physical ranges of what it reads. The fields' ranges are checked by
 * the parser as it reads each value (foam_range: the error names the file, line, byte,
 * cell, value and range); the options' own ranges in options.c; here the ranges that
 * need the mesh, the gas or the selected times, and the report of clipped values. */
#ifndef BFB_RANGES_H
#define BFB_RANGES_H

#include "analysis.h"
#include "foamio.h"
#include "times.h"

/* Gas, solid and mass fractions outside [0, 1] by at most this much are round-off and
 * are clipped onto the bound (and counted); further out they are an error. Why 1e-6:
 * writing cannot leave [0, 1] (rounding to any precision keeps 0 and 1), the solver's
 * arithmetic can: a bounded fraction strays by its limiter's and linear solver's
 * tolerance (MULES, 1 - sum of the particles' volume fractions: 1e-16 .. 1e-8 in double
 * precision) and by a few float epsilons (1.2e-7 each) in a single-precision build.
 * 1e-6 is above these and far below any physical deviation (a 1.5, a temperature or a
 * percentage taken for a fraction); clipping changes a cell's gas volume by at most 1e-6
 * of the cell, below the resolution of the threshold and of the bed height. */
#define BFB_FRACTION_CLIP_TOL 1e-6
/* Absolute temperature (K): above 0; 1e4 K is above any fluidised bed (and catches a
 * pressure field taken for T). */
#define BFB_T_MAX_K 1e4

typedef struct {
    foam_range r;
    char what[200];
} bfb_field_range;

/* The -field gas fraction (or -solidField solid fraction), in [0, 1] with clipping. */
void bfb_range_gas_fraction(const bfb_options *o, bfb_field_range *fr);
/* The -T temperature field, (0, BFB_T_MAX_K] K, not clipped. */
void bfb_range_temperature(const bfb_options *o, bfb_field_range *fr);
/* A mass-fraction field of a species, [0, 1] with clipping. */
void bfb_range_mass_fraction(const char *species, const char *field, bfb_field_range *fr);

/* After bfb_setup and bfb_settled_bed: -H0 within the mesh height, -A0 within the bed
 * area, every -bins section holding a cell centre, -U above U_mf (|g| > 0 is checked
 * where constant/g is read). 0 or -1 (message printed). Incomplete correlation inputs
 * are noted. */
int bfb_check_case_options(const bfb_ctx *C);

/* The -average window holds at least one of the nt selected times. 0 or -1. */
int bfb_check_average_window(const bfb_options *o, const bfb_time_dir *times, int nt);

/* The clipped values of the run, on stderr (nothing when none was clipped). */
void bfb_report_clipped(const bfb_ctx *C);

#endif
