/* bfbBubbles: the analysis of a case, time by time (section 2.3 of the model paper;
 * statistics Eqs. (24)-(32)). The context holds the mesh, the per-mesh preparation and
 * the results that the output part writes. */
#ifndef BFB_ANALYSIS_H
#define BFB_ANALYSIS_H

#include "bubbles.h"
#include "label.h"
#include "mesh.h"
#include "times.h"

#define BFB_NQBINS 20 /* solid-holdup bins of width 0.05 for the heat-transfer profile */

typedef struct {
    bfb_options *o;
    bfb_mesh m;
    double *h;            /* cell-centre height above the bottom (m) */
    double *acell;        /* cell area in the x-y plane, Eq. (25): V / (z extent) */
    int32_t *bin;         /* Eq. (31) section of each cell */
    uint8_t *wallc, *outc;
    double hmin, hmax, htop; /* htop = hmax - hmin (m) */
    int nbins;
    double *bin_vol;
    /* per time scratch */
    uint8_t *mask;
    int32_t *label, *work, *prev_label;
    int32_t *lo_off, *lo_adj, *lo_dom; /* lower adjacency for the chosen connectivity, built once */
    bfb_grid grid;        /* n[0] > 0: the mesh is a raster-ordered structured grid, labelled by runs */
    long prev_nb, prev_first;
    double prev_time;
    int next_track;
    /* results */
    bfb_bubble_vec all;
    bfb_event_vec ev;
    bfb_time_stats *ts;
    int nt;
    double *eps_prof_sum; /* nbins: sum over times of the section-mean voidage */
    int nprof_times;
    /* settled bed (bfb_settled_bed): H_0 by each rule and by the -bedSurface rule (m) */
    double H0_first, H0_top, H0;
    char H0_source[320];
    char species_source[1200]; /* where the species' field names come from */
    /* particles */
    int have_particles, missing_particles;
    long outside_particles;         /* cell -1 in particles.h5, summed over the times */
    long q_count[BFB_NQBINS];
    double q_sum[5][BFB_NQBINS];
    double setup_s;       /* mesh reading and topology preparation (s) */
    /* fraction values clipped onto [0, 1] (ranges.h): [0] the gas fraction, [1 + s] species s */
    long clip_count[1 + BFB_MAX_SPECIES];
    int clip_times[1 + BFB_MAX_SPECIES];
    double clip_worst[1 + BFB_MAX_SPECIES];
    long clip_settled;    /* in the settled bed's field (H_0) */
} bfb_ctx;

/* Mesh, gravity and heights, Eq. (31) sections, patches, cell adjacency. 0 or -1. */
int bfb_setup(bfb_ctx *C);

/* The species' field names (o->species_field), matched against the case's thermo list
 * (species.h); without a list, against the files of first_time_dir ignoring case.
 * Default species the thermo does not list are dropped with a note (all of them for a
 * single gas: thermophysicalProperties without a list); a name given with -species
 * that a list lacks is an error. 0 or -1. */
int bfb_resolve_species(bfb_ctx *C, const char *first_time_dir);

/* Eq. (31) on one gas-fraction field: the section means (sec, nbins, may be NULL) and
 * the bed expansion height by the 'first' and the 'top' rule (m above the bottom). */
void bfb_bed_heights(const bfb_ctx *C, const double *eps, double *sec, double *first, double *top);

/* H_0, the settled bed's height: -H0, else both rules on the field of -settledTime or
 * of the earliest time directory that has the field (selected or not). 0 or -1. */
int bfb_settled_bed(bfb_ctx *C);

/* One time directory: bed heights, bubbles, phases, tracking, particles. 0 or -1. */
int bfb_analyse_time(bfb_ctx *C, int ti, const bfb_time_dir *td);

/* Bubbles of time ti matched to those of the previous time (tracking.c). */
void bfb_track(bfb_ctx *C, int ti, double t, long first, long nb);

void bfb_ctx_free(bfb_ctx *C);

#endif
