/* Connected-component labelling of bubble-gas cells (paper section 2.3).
 *
 * The paper's iterative neighbour search (Fig. 1) defines the result: a bubble
 * is a maximal set of above-threshold cells connected through neighbours. We get
 * the same sets in O(N) with union-find, every link going from a larger root
 * index to a smaller one (so each root is its set's lowest cell).
 *
 * The per-time labelling (bfb_label_lower) runs one raster-order pass over the
 * cells, as scipy.ndimage.label does on an array: each gas cell looks only at
 * its lower-numbered neighbours, given once per mesh as a CSR ("lower
 * adjacency"), built from the faces (face connectivity) or from the cells
 * around every point (-vertexConnectivity, the Fig. 1 stencil). On a mesh
 * recognised as a structured grid (bfb_grid_detect) bfb_label_grid gives the
 * same result from runs of gas cells along the rows. */
#ifndef BFB_LABEL_H
#define BFB_LABEL_H

#include <stdint.h>

/* Lower adjacency: lo_off[c]..lo_off[c+1] index lo_adj, the neighbours b < c of c.
 * From the internal faces (any order). Arrays are malloc'ed; returns 0 or -1. */
int bfb_lower_from_faces(long ncells, long ninternal, const int32_t *owner, const int32_t *neighbour,
                         int32_t **lo_off, int32_t **lo_adj);
/* From the cell -> points CSR: cells sharing at least one point. lo_dom[c] is
 * a lower neighbour sharing a point with all the others (-1: none); it is not
 * repeated in lo_adj (see mark_dominators in label.c). */
int bfb_lower_from_points(long ncells, long npoints, const int32_t *cp_off, const int32_t *cp_pts,
                          int32_t **lo_off, int32_t **lo_adj, int32_t **lo_dom);

/* mask[c] = eps[c] > threshold (bytes 0/1); label[c] = 0..n-1 for gas cells, -1 otherwise,
 * numbered by each component's lowest cell index (the numbering of
 * scipy.ndimage.label on a raster-ordered array, minus one). work: ncells int32.
 * lo_dom: from bfb_lower_from_points, or NULL (faces). Returns the number of components. */
long bfb_label_lower(long ncells, const int32_t *lo_off, const int32_t *lo_adj, const int32_t *lo_dom,
                     const double *eps, double threshold, uint8_t *mask, int32_t *label, int32_t *work);

/* Structured grids. bfb_grid_detect checks, once per mesh, whether a lower
 * adjacency (lo_dom may be NULL) is exactly that of an n[0] x n[1] x n[2] block
 * of cells numbered in raster order, n[0] fastest (blockMesh's numbering of a
 * single block; a one-cell-thick 2-D mesh has n[2] = 1), with face (6/4
 * neighbours) or point (26/8 neighbours) connectivity. If so it fills g (and
 * allocates its run buffers) and returns 1; 0 if not (g zeroed, use
 * bfb_label_lower), -1 on allocation failure. */
typedef struct {
    long n[3];
    int vertex;           /* 1: point connectivity, 0: face */
    void *runs;           /* (start, end) columns of every run, worst case (ncells + rows) / 2 */
    int32_t *rowrun;      /* first run of each row, rows + 1 */
    uint64_t *bits;       /* one row of the mask, bit-packed, plus a zero word */
} bfb_grid;
int bfb_grid_detect(long ncells, const int32_t *lo_off, const int32_t *lo_adj, const int32_t *lo_dom, bfb_grid *g);
void bfb_grid_free(bfb_grid *g);
/* Same result as bfb_label_lower with the adjacency g was detected from, by
 * runs of gas cells along the rows: a run joins the runs of the neighbouring
 * earlier rows that overlap it (widened by one cell for point connectivity).
 * work: ncells int32 (run parents). mask may be NULL (not written). */
long bfb_label_grid(const bfb_grid *g, const double *eps, double threshold, uint8_t *mask, int32_t *label,
                    int32_t *work);

/* Reference labellings straight from the mesh (mask bytes must be 0 or 1; used by the tests to check the
 * fast path): union over internal faces whose two cells are gas, or over the
 * gas cells around each point. Same output convention. */
long bfb_label_faces(long ncells, long ninternal, const int32_t *owner, const int32_t *neighbour,
                     const uint8_t *mask, int32_t *label, int32_t *work);
long bfb_label_points(long ncells, long npoints, const int32_t *cp_off, const int32_t *cp_pts,
                      const uint8_t *mask, int32_t *label, int32_t *work, int32_t *point_rep);

/* Drop points whose set of cells equals that of another point (in a one-cell-
 * thick mesh the front and back copies of each point): they add no
 * connections. Writes a reduced cell->points CSR into new arrays (malloc).
 * Returns 0, or -1 on allocation failure. */
int bfb_reduce_cell_points(long ncells, long npoints, const int32_t *cp_off, const int32_t *cp_pts,
                           int32_t **out_off, int32_t **out_pts);

/* The paper's seed-based search (breadth first from one cell), for tests and
 * for the Fig. 1 check: cells of the bubble containing seed, in visit order.
 * adjacency: CSR cell->cells. Returns the count written to out (capacity ncells). */
long bfb_bubble_from_seed(long ncells, const int32_t *adj_off, const int32_t *adj, const uint8_t *mask,
                          int32_t seed, int32_t *out, uint8_t *visited);

#endif
