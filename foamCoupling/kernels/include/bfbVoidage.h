/* bfbVoidage.h -- gas volume fraction eps_g per cell from particle positions.
 *
 * Three models (issue 4, "Voidage"):
 *  - centre   (bfb_voidage_centre): paper Eq. (5),
 *             eps_g = 1 - (1/V_c) sum_{i in c} V_p,i, the whole particle volume
 *             goes to the cell holding its centre.
 *  - divided, sampled (bfb_voidage_divided_sampled): any mesh.  Each sphere is
 *             represented by the fixed 32-point quadrature below; each point's
 *             share of the volume goes to the cell a caller-supplied locator
 *             returns for it.
 *  - divided, exact box (bfb_voidage_divided_box): uniform axis-aligned
 *             hexahedra (the paper's 0.5 mm mesh); sphere-box intersection
 *             volumes computed in closed form.
 * Volume that falls outside the mesh (a particle touching a wall, or sample
 * points off the local mesh) is redistributed over the particle's in-mesh
 * cells in proportion, so every located particle deposits exactly V_p.
 * All models then clip eps_g to [eps_min, eps_max] and count clipped cells.
 *
 * Sampled quadrature (BFB_SPHERE_QUAD_NPOINTS = 32 points, equal weights 1/32),
 * points in units of the radius R:
 *   8 points  (+-s, +-s, +-s),                  s = 0.220939382628604964
 *   24 points all permutations of (+-a, +-a, +-b), a = 0.301714183441842541,
 *                                                  b = 0.754402341077846383
 * (radii 0.3827 R and 0.8667 R).  s, a, b solve the moment equations, so the
 * rule integrates every polynomial of degree <= 5 over the ball exactly.  No
 * point has a zero coordinate and the set is invariant under the 48 symmetries
 * of the cube, so a sphere centred on a face, edge or corner of an
 * axis-aligned mesh is split exactly 1/2, 1/4, 1/8; a rule that includes the
 * sphere centre (as the 29-point CFDEM-style division does) cannot, since that
 * point lies on the face.  Otherwise the split is approximate (granularity
 * 1/32 of V_p; against the exact split, mean error 0.05 and worst 0.18 of V_p
 * per cell for d = 0.8 h); use the exact box model where the mesh allows.
 */
#ifndef BFB_VOIDAGE_H
#define BFB_VOIDAGE_H

#include "bfbKernels.h"
#include "bfbLocate.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BFB_SPHERE_QUAD_NPOINTS 32

/* Quadrature points in the unit ball, [BFB_SPHERE_QUAD_NPOINTS][3], and weights
 * (each 1/32, summing to 1). */
const double (*bfb_sphere_quadrature_points(void))[3];
const double *bfb_sphere_quadrature_weights(void);

/* Exact volume (m^3) of the intersection of the ball (centre c, radius R) with
 * the axis-aligned box [lo, hi].  Closed form via the divergence theorem:
 * V = (1/3) [R A_s + sum_faces d_f A_f], A_s the sphere area inside the box
 * (Archimedes' hat-box theorem integrated in closed form), A_f the area of each
 * box face inside the ball, d_f the signed distance of face f from c. */
double bfb_sphere_box_volume(const double c[3], double R, const double lo[3],
                             const double hi[3]);

/* Per-particle volume fractions over cells (sum to 1).  On success *n_out cells
 * and fractions are written.  BFB_ERANGE if cap is too small (*n_out then holds
 * the capacity needed), BFB_ENOTFOUND if no part of the particle is in a cell. */
int bfb_sphere_sample_fractions(const double xc[3], double d_p_m, bfb_label centre_cell,
                                bfb_locate_fn locate, void *user, size_t cap,
                                bfb_label *cells, double *frac, size_t *n_out);
int bfb_sphere_box_mesh_fractions(const bfb_box_mesh *mesh, const double xc[3],
                                  double d_p_m, size_t cap, bfb_label *cells,
                                  double *frac, size_t *n_out);

typedef struct {
    size_t n_clipped_min;    /* cells where eps_g < eps_min, set to eps_min */
    size_t n_clipped_max;    /* cells where eps_g > eps_max, set to eps_max */
    size_t n_clipped;        /* sum of the two */
    size_t n_particles_lost; /* particles in no cell: their volume is not deposited */
    double V_solid_m3;       /* total solid volume deposited */
    double V_clipped_m3;     /* particle volume beyond eps_min in the cells clipped there:
                                what the gas does not see, m^3 */
} bfb_voidage_stats;

/* Common arguments:
 *   x      [3 n_p] particle centres, m;  d_p [n_p] diameters, m
 *   V_c    [n_cells] cell volumes, m^3
 *   0 < eps_min <= eps_max <= 1
 *   eps_g  [n_cells] output;  V_solid [n_cells] output solid volume per cell
 *          before clipping, m^3 (may be NULL; rho_p V_solid is the catalyst mass)
 *   stats  may be NULL.
 * BFB_EINVAL on bad arguments (nothing is written then). */

/* Eq. (5).  cell[i] is the cell of particle i's centre (-1: lost). */
int bfb_voidage_centre(size_t n_p, const bfb_label *cell, const double *d_p,
                       size_t n_cells, const double *V_c, double eps_min,
                       double eps_max, double *eps_g, double *V_solid,
                       bfb_voidage_stats *stats);
/* Divided over the cells the 32 sample points fall in; cell[i] is the centre
 * cell (-1: lost), passed to locate() as the hint. */
int bfb_voidage_divided_sampled(size_t n_p, const double *x, const double *d_p,
                                const bfb_label *cell, bfb_locate_fn locate,
                                void *user, size_t n_cells, const double *V_c,
                                double eps_min, double eps_max, double *eps_g,
                                double *V_solid, bfb_voidage_stats *stats);
/* Divided exactly over a uniform box mesh (cell volumes from the mesh). */
int bfb_voidage_divided_box(const bfb_box_mesh *mesh, size_t n_p, const double *x,
                            const double *d_p, double eps_min, double eps_max,
                            double *eps_g, double *V_solid, bfb_voidage_stats *stats);

/* ---- per-particle cell weights and the voidage from them ----
 * Particle i's share of its volume in cell cells[q] is weights[q], q = offsets[i] ..
 * offsets[i+1]-1 (the weights of one particle sum to 1; no entries: the particle is in no
 * cell).  One set of weights serves the voidage and every exchange assembled on cells
 * (momentum, heat, the pressure force's hand-over), so that what a particle deposits and
 * what it exchanges go to the same cells. */

/* Centre model: one entry (cell[i], 1) per located particle.  offsets [n_p + 1]; cells and
 * weights need room for n_p entries.  BFB_EINVAL on NULL arrays. */
int bfb_particle_weights_centre(size_t n_p, const bfb_label *cell, size_t n_cells,
                                size_t *offsets, bfb_label *cells, double *weights);

/* Divided model over the 32 sample points (bfb_sphere_sample_fractions); cell[i] is the
 * centre cell (-1: lost).  cells and weights need room for BFB_SPHERE_QUAD_NPOINTS n_p
 * entries.  *n_lost (may be NULL): particles in no cell. */
int bfb_particle_weights_sampled(size_t n_p, const double *x, const double *d_p,
                                 const bfb_label *cell, bfb_locate_fn locate, void *user,
                                 size_t n_cells, size_t *offsets, bfb_label *cells,
                                 double *weights, size_t *n_lost);

/* eps_g from the weights: V_raw,c = sum_i w_ic V_p,i, eps_g = 1 - V_raw/V_c clipped to
 * [eps_min, eps_max].  V_particles (may be NULL): V_raw per cell, m^3, the particles' own
 * volume (the denominator that hands a cell's force or heat to its particles in
 * proportion to their volume there).  solid_scale (may be NULL): (1 - eps_g) V_c/V_raw
 * per cell, 1 where V_raw = 0: the fraction of its particles' volume that the (clipped)
 * gas fraction represents; a particle's drag and heat transfer scaled by it make the
 * cell's exchange that of the clipped solid fraction.  stats (may be NULL). */
int bfb_voidage_weighted(size_t n_p, const size_t *offsets, const bfb_label *cells,
                         const double *weights, const double *d_p, size_t n_cells,
                         const double *V_c, double eps_min, double eps_max, double *eps_g,
                         double *V_particles, double *solid_scale, bfb_voidage_stats *stats);

#ifdef __cplusplus
}
#endif
#endif /* BFB_VOIDAGE_H */
