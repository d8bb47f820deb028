/* A tiny C API over the labeller for ctypes (benchmarks/bubbles_speed): the
 * same code that bfbBubbles runs, the once-per-mesh topology preparation and
 * the per-time labelling (threshold fused in), on caller-owned buffers so that
 * nothing is allocated per call. */
#include "label.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Lower adjacency into caller buffers: lo_off (ncells+1) and lo_adj (capacity
 * cap). Returns the number of entries, or -1 (allocation failure or cap too small).
 * mode 0: from internal faces (a = owner, b = neighbour, n = ninternal);
 * mode 1: from a cell->points CSR (a = offsets, b = points, n = npoints),
 * reduced as bfbBubbles does; lo_dom (ncells) gets the dominators (-1 for mode 0). */
long bfb_api_lower(int mode, long ncells, long n, const int32_t *a, const int32_t *b,
                   int32_t *lo_off, int32_t *lo_adj, int32_t *lo_dom, long cap)
{
    int32_t *o = NULL, *j = NULL, *d = NULL;
    int r;
    if (mode == 0) r = bfb_lower_from_faces(ncells, n, a, b, &o, &j);
    else {
        int32_t *ro, *rp;
        if (bfb_reduce_cell_points(ncells, n, a, b, &ro, &rp) < 0) return -1;
        r = bfb_lower_from_points(ncells, n, ro, rp, &o, &j, &d);
        free(ro); free(rp);
    }
    if (r < 0) return -1;
    long k = o[ncells];
    if (k > cap) { free(o); free(j); free(d); return -1; }
    memcpy(lo_off, o, sizeof(int32_t) * ((size_t)ncells + 1));
    memcpy(lo_adj, j, sizeof(int32_t) * (size_t)k);
    if (d) memcpy(lo_dom, d, sizeof(int32_t) * (size_t)ncells);
    else memset(lo_dom, 0xff, sizeof(int32_t) * (size_t)ncells);
    free(o); free(j); free(d);
    return k;
}

/* lo_dom: NULL for face connectivity. */
long bfb_api_label(long ncells, const int32_t *lo_off, const int32_t *lo_adj, const int32_t *lo_dom,
                   const double *eps, double thr, int32_t *label, uint8_t *mask, int32_t *work)
{
    return bfb_label_lower(ncells, lo_off, lo_adj, lo_dom, eps, thr, mask, label, work);
}

/* Structured-grid labelling (what bfbBubbles uses when bfb_grid_detect
 * recognises the mesh): returns a handle, or NULL when the lower adjacency is
 * not that of a raster-ordered structured grid (or on allocation failure).
 * dims (4 longs, may be NULL): n[0], n[1], n[2] and 1 for point connectivity. */
void *bfb_api_grid_new(long ncells, const int32_t *lo_off, const int32_t *lo_adj, const int32_t *lo_dom, long *dims)
{
    bfb_grid *g = malloc(sizeof *g);
    if (!g) return NULL;
    if (bfb_grid_detect(ncells, lo_off, lo_adj, lo_dom, g) != 1) { free(g); return NULL; }
    if (dims) { dims[0] = g->n[0]; dims[1] = g->n[1]; dims[2] = g->n[2]; dims[3] = g->vertex; }
    return g;
}

long bfb_api_grid_label(void *g, const double *eps, double thr, int32_t *label, uint8_t *mask, int32_t *work)
{
    return bfb_label_grid(g, eps, thr, mask, label, work);
}

void bfb_api_grid_free(void *g)
{
    if (g) bfb_grid_free(g);
    free(g);
}
