/* A C API over bubbles' OpenFOAM reader (foamio.h, mesh.h) for Python's ctypes
 * (bubbles/python/bfbfoam.py): the mesh's cell geometry and a volField's internal
 * values, ASCII or binary, plain or gzip, with the reader's named errors.  Buffers
 * are the caller's; a mesh is an opaque handle. */
#include "foamio.h"
#include "mesh.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Reads <case_dir>/constant/polyMesh and its geometry (as OpenFOAM computes it).
 * NULL with err set on failure. */
void *bfb_foam_mesh_open(const char *case_dir, char *err, size_t errlen)
{
    bfb_mesh *m = calloc(1, sizeof *m);
    if (!m) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (bfb_mesh_read(case_dir, m, err, errlen) < 0 || bfb_mesh_finish(m, err, errlen) < 0) {
        bfb_mesh_free(m);
        free(m);
        return NULL;
    }
    return m;
}

long bfb_foam_mesh_cells(const void *mesh) { return ((const bfb_mesh *)mesh)->ncells; }

/* Copies the cell centres (3 n), volumes (n) and bounding boxes (3 n each) into the
 * caller's buffers; any may be NULL. */
void bfb_foam_mesh_geometry(const void *mesh, double *centre, double *volume, double *lo, double *hi)
{
    const bfb_mesh *m = mesh;
    const size_t n = (size_t)m->ncells;
    if (centre) memcpy(centre, m->cell_ctr, 3 * n * sizeof *centre);
    if (volume) memcpy(volume, m->cell_vol, n * sizeof *volume);
    if (lo) memcpy(lo, m->cell_min, 3 * n * sizeof *lo);
    if (hi) memcpy(hi, m->cell_max, 3 * n * sizeof *hi);
}

void bfb_foam_mesh_close(void *mesh)
{
    if (!mesh) return;
    bfb_mesh_free(mesh);
    free(mesh);
}

/* The internalField of `path` (ncomp 1 or 3, ncells values each) into out.
 * 0, or -1 with err naming the file, the line or byte and what was expected. */
int bfb_foam_read_field(const char *path, int ncomp, long ncells, double *out, char *err, size_t errlen)
{
    double *values = NULL;
    if (foam_read_field(path, ncomp, ncells, &values, err, errlen) < 0) return -1;
    memcpy(out, values, (size_t)ncells * (size_t)ncomp * sizeof *out);
    free(values);
    return 0;
}
