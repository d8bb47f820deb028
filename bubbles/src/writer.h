/* bfbBubbles: the outputs, bubbles.h5 (groups perTime, bubbles, events, tracks,
 * averages, profiles, particles), bubbles_summary.csv, bubbles_averages.csv, and the
 * bubbleLabel field of -writeLabels. Every file is written to a temporary name and
 * renamed; the three output files are replaced as one set (outset.h). */
#ifndef BFB_WRITER_H
#define BFB_WRITER_H

#include <stdint.h>

#include "analysis.h"

/* What the d_b(h) correlations are evaluated with, and how they read for this bed. */
typedef struct {
    double Umf;                 /* m/s, NaN when neither -Umf nor Wen-Yu's inputs are given */
    const char *Umf_source;
    double area;                /* bed cross-section A (m^2) */
    double width, depth;        /* the mesh's horizontal extents (m): a quasi-2-D bed's width and depth */
    double Dt;                  /* sqrt(4 A / pi) (m) */
    char area_source[256], Dt_source[256];
    double Db0, DbM, Dlim;      /* Horio-Nonaka: porous-plate initial, maximum and limiting size (m) */
    char hn_note[256];          /* how the Horio-Nonaka curve behaves here ("" without U, U_mf) */
} bfb_correlation_inputs;

void bfb_correlation_inputs_get(const bfb_ctx *C, bfb_correlation_inputs *ci);

/* bubbles.h5, bubbles_summary.csv, bubbles_averages.csv and their manifest in o->out_dir,
 * as one set (outset.h). 0 or -1. */
int bfb_write_outputs(const bfb_ctx *C);

/* <tdir>/bubbleLabel: bubble index, -1 no bubble gas, -2 gas excluded as freeboard. */
int bfb_write_label_field(const bfb_mesh *m, const char *tdir, const char *tname, const int32_t *lab);

#endif
