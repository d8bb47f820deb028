/* bfbHeatPairs: the pair sums of contact and particle-gas-particle conduction over a list
 * of pairs (bfbPairList.h), for the pair loop of fix heat/gran/bfb.
 *
 * Each pair's fluxes are those of bfb_heat_pair (bfbHeat.h): the conductances H_pp and
 * H_pgp = k_g I (the lens integral from a table, or the closed form), times the exact
 * two-body factor phi(lambda h) if 'exact', times T_j - T_i (to round-off: the pair loop
 * takes R_c of equal spheres from the squared distance).  A particle's data is split by
 * how often it changes: its position and temperature, one 32-byte record repacked every
 * evaluation, and its radius, 1/(m c_p), type and ID, repacked when LIGGGHTS re-neighbours.
 * The scattered reads of a 5e4-particle bed outgrow the caches, so a bed of one size and
 * one material (uniform_r, uniform_inv_c) reads the per-step records alone.
 *
 * On x86-64 CPUs with AVX2 the local pairs are evaluated four at a time, with no fused
 * multiply-add: the same operations in the same order as the scalar code, so the results
 * are bit-identical to it (tested): conduction + pgp 4.5 ns per pair against 15-16 ns
 * scalar on the settled 5e4-particle bed (bfbHeatPairsBench, 2026-12-17).  An eight-pair
 * AVX-512 form of an earlier kernel gained 5% and was left out, as did compiling this one
 * for AVX-512VL's 32 registers (no gain).  No lane raises a
 * floating-point exception (OpenFOAM traps them; tested with the traps on).  All SI: m, K,
 * W, W/K, J/K, s. */
#ifndef BFB_HEAT_PAIRS_H
#define BFB_HEAT_PAIRS_H

#include "bfbHeat.h"
#include "bfbPairList.h"

#ifdef __cplusplus
extern "C" {
#endif

/* per evaluation */
typedef struct {
    double x, y, z; /* m */
    double T;       /* K */
} bfb_heat_state;

/* per re-neighbouring */
typedef struct {
    double r;      /* m */
    double inv_c;  /* 1/(m c_p), K/J */
    int type;      /* 1..ntypes; -1: not in the group (skipped if group_only) */
    int tag;       /* atom ID: the order of a pair across ranks */
    double unused; /* a 32-byte record */
} bfb_heat_atom;

typedef struct {
    const bfb_heat_state *state;
    const bfb_heat_atom *atom;
    const double *kg; /* gas conductivity at each particle, W/(m K), or NULL: the model's kg */
} bfb_heat_particles;

typedef struct {
    double pp, pgp; /* W received */
    double contacts; /* overlapping partners */
    double unused;   /* two per cache line */
} bfb_heat_sums;

/* The lens table for the size pair (ri, rj), or NULL for the closed form. */
typedef const bfb_heat_pgp_table *(*bfb_heat_table_lookup)(void *context, double ri, double rj);

typedef struct {
    int conduction, pgp;          /* modes on */
    int exact;                    /* 1: times phi(lambda h); 0: explicit */
    int contact_mode;             /* enum bfb_heat_contact_mode */
    const double *contact_factor; /* 4 k_a k_b/(k_a + k_b) for types a, b: [a * ntypes1 + b] */
    int ntypes1;                  /* ntypes + 1 */
    bfb_heat_lens lens;
    double h;                     /* s: how long the fluxes are held (N dt) */
    int group_only;               /* skip atoms of type -1 */
    /* pgp: one size class: its table; else (NULL) 'lookup' per size pair, or with no
     * lookup the closed form */
    const bfb_heat_pgp_table *table;
    bfb_heat_table_lookup lookup;
    void *lookup_context;
    double kg;                    /* W/(m K): the gas conductivity if the particles give none */
    /* > 0: every particle given (local and ghost) has this radius (m) / this 1/(m c_p)
     * (K/J); 0: they differ */
    double uniform_r, uniform_inv_c;
    int simd;                     /* 1: four pairs at a time where possible */
} bfb_heat_pairs_model;

/* Adds the pairs' fluxes (W) and contacts to sums[].  across = 0: both atoms local (i < j),
 * both are added to; across = 1: j is a ghost, only i is added to, and each pair is
 * evaluated in the order of the IDs so that the rank owning j gets the bit-identical
 * opposite flux.  Pairs in any order; runs of one i (as bfbPairList gives them) keep i's
 * sums in registers in the scalar loop. */
void bfb_heat_pairs_sum(const bfb_heat_pairs_model *model, const bfb_heat_particles *particles,
                        const bfb_pair *pairs, int n, int across, bfb_heat_sums *sums);

/* 1 if this CPU runs the four-pair path. */
int bfb_heat_pairs_simd_available(void);

#ifdef __cplusplus
}
#endif
#endif
