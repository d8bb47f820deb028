/* bfbLocate.h -- finding the cell that contains a point, without OpenFOAM.
 *
 * Two mesh descriptions:
 *  - bfb_box_mesh: a uniform structured box (the paper's 0.5 mm mesh);
 *    location is an O(1) index computation.
 *  - bfb_poly_mesh: OpenFOAM's face-based polyhedral description passed as
 *    plain arrays (owner, neighbour, face centres Cf, face area vectors Sf
 *    pointing out of the owner, cell centres C, and the cell->faces list).
 *    Location walks from a start cell (the particle's previous cell) towards
 *    the point and falls back to a brute-force search if the walk fails.
 * Cells are assumed convex (OpenFOAM's face-plane containment test, as
 * polyMesh::pointInCell with FACE_PLANES); that is exact for hexahedra with
 * planar faces, which blockMesh/snappy background meshes of a BFB are.
 */
#ifndef BFB_LOCATE_H
#define BFB_LOCATE_H

#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- uniform structured box ---------------------------------------------
 * Cell (i,j,k) spans origin + [i,i+1] spacing[0] x ... ; its index is
 * i + n[0] (j + n[1] k), the order blockMesh gives a single hex block. */
typedef struct {
    double origin[3];  /* m, minimum corner */
    double spacing[3]; /* m, cell size per axis, > 0 */
    bfb_label n[3];    /* cells per axis, > 0 */
} bfb_box_mesh;

/* BFB_OK if the description is usable (positive finite sizes, counts whose
 * product fits in bfb_label). */
int bfb_box_mesh_check(const bfb_box_mesh *m);
bfb_label bfb_box_mesh_n_cells(const bfb_box_mesh *m);
bfb_label bfb_box_mesh_cell_index(const bfb_box_mesh *m, bfb_label i, bfb_label j,
                                  bfb_label k);
/* Cell bounds, m. */
void bfb_box_mesh_cell_bounds(const bfb_box_mesh *m, bfb_label cell, double lo[3],
                              double hi[3]);
/* O(1) location.  A point on an interior face belongs to the upper cell; a
 * point on the maximum boundary belongs to the last cell.  -1 if outside. */
bfb_label bfb_box_mesh_locate(const bfb_box_mesh *m, const double x[3]);

/* ---- face-based polyhedral mesh ------------------------------------------
 * All arrays are borrowed (not copied).  Faces 0..n_internal_faces-1 are
 * internal (have a neighbour), as in OpenFOAM. */
typedef struct {
    bfb_label n_cells;
    bfb_label n_faces;
    bfb_label n_internal_faces;
    const bfb_label *owner;             /* [n_faces] */
    const bfb_label *neighbour;         /* [n_internal_faces] */
    const double *face_centres;         /* [3 n_faces], m */
    const double *face_areas;           /* [3 n_faces], m^2, out of the owner */
    const double *cell_centres;         /* [3 n_cells], m */
    const bfb_label *cell_face_offsets; /* [n_cells + 1] */
    const bfb_label *cell_faces;        /* [cell_face_offsets[n_cells]] */
} bfb_poly_mesh;

/* Builds the cell->faces CSR from owner/neighbour (OpenFOAM has it as
 * mesh.cells(), but this saves the C++ side a conversion).  offsets has
 * n_cells+1 entries, cell_faces n_internal_faces + n_faces entries. */
int bfb_poly_mesh_build_cell_faces(bfb_label n_cells, bfb_label n_faces,
                                   bfb_label n_internal_faces, const bfb_label *owner,
                                   const bfb_label *neighbour, bfb_label *offsets,
                                   bfb_label *cell_faces);

/* 1 if x is inside cell (or within tol_m of its boundary), else 0:
 * (x - Cf) . Sf_out <= tol_m |Sf| for every face of the cell. */
int bfb_poly_mesh_point_in_cell(const bfb_poly_mesh *m, bfb_label cell, const double x[3],
                                double tol_m);

typedef struct {
    int n_steps;       /* cells visited by the walk */
    int used_fallback; /* 1 if the brute-force search was needed */
} bfb_locate_info;

/* Walk from start_cell towards x: in the current cell, follow the segment from
 * the cell centre to x out through the face it crosses first (smallest
 * positive line parameter), repeat.  Falls back to the brute-force search
 * if start_cell is invalid, the walk reaches a boundary face, or it exceeds
 * max_steps (<= 0 means n_cells).  Returns the cell or -1 if x is in no cell.
 * info may be NULL. */
bfb_label bfb_poly_mesh_locate(const bfb_poly_mesh *m, const double x[3],
                               bfb_label start_cell, double tol_m, int max_steps,
                               bfb_locate_info *info);
/* O(n_cells) search over all cells; -1 if none contains x. */
bfb_label bfb_poly_mesh_locate_brute(const bfb_poly_mesh *m, const double x[3],
                                     double tol_m);

/* Batch form: cell[i] holds particle i's previous cell on entry (or -1) and
 * its new cell on exit.  Optional statistics: total walk steps and number of
 * fallbacks.  Returns the number of particles found in no cell. */
size_t bfb_poly_mesh_locate_particles(const bfb_poly_mesh *m, size_t n, const double *x,
                                      bfb_label *cell, double tol_m, size_t *n_steps,
                                      size_t *n_fallback);

/* A poly mesh that owns its arrays, e.g. built from a box mesh. */
typedef struct {
    bfb_poly_mesh mesh;
    void *storage; /* single allocation holding all arrays */
} bfb_poly_mesh_owned;

/* Face-based description of a box mesh in OpenFOAM's layout: internal faces
 * first, each with owner < neighbour, then the boundary faces; area vectors
 * point out of the owner.  Free with bfb_poly_mesh_owned_free. */
int bfb_poly_mesh_from_box(const bfb_box_mesh *box, bfb_poly_mesh_owned *out);
void bfb_poly_mesh_owned_free(bfb_poly_mesh_owned *p);

/* ---- point-locator callbacks --------------------------------------------
 * The voidage kernels ask a caller-supplied function for the cell of a point;
 * hint is a nearby cell (the particle's centre cell), usable as the start of
 * a walk.  Return -1 if the point is in no (local) cell. */
typedef bfb_label (*bfb_locate_fn)(const double x[3], bfb_label hint, void *user);

/* Ready-made callbacks: user = (const bfb_box_mesh *) ... */
bfb_label bfb_locate_fn_box(const double x[3], bfb_label hint, void *user);
/* ... and user = (bfb_poly_locator *), a walk from hint with tolerance tol_m. */
typedef struct {
    const bfb_poly_mesh *mesh;
    double tol_m;
} bfb_poly_locator;
bfb_label bfb_locate_fn_poly(const double x[3], bfb_label hint, void *user);

#ifdef __cplusplus
}
#endif
#endif /* BFB_LOCATE_H */
