/* constant/polyMesh reader and cell geometry computed as OpenFOAM does
 * (primitiveMeshFaceCentresAndAreas.C, primitiveMeshCellCentresAndVols.C). */
#ifndef BFB_MESH_H
#define BFB_MESH_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    char name[128];
    char type[64];
    int32_t start, size;
} bfb_patch;

typedef struct {
    char dir[1100];           /* "<case>/constant/polyMesh", for messages */
    long npoints, nfaces, ninternal, ncells;
    double *points;           /* 3*npoints */
    int32_t *face_off, *face_pts;
    int32_t *owner, *neighbour; /* neighbour has ninternal entries */
    int npatches;
    bfb_patch *patches;
    /* geometry */
    double *face_ctr, *face_area; /* 3*nfaces each (area vector) */
    double *cell_ctr;         /* 3*ncells */
    double *cell_vol;         /* ncells */
    double *cell_min, *cell_max; /* 3*ncells: bounding box of the cell's points */
    /* optional: cell -> points CSR, built for -vertexConnectivity */
    int32_t *cp_off, *cp_pts;
} bfb_mesh;

/* Read case/constant/polyMesh (plain or .gz files). Returns 0 or -1 with err. */
int bfb_mesh_read(const char *case_dir, bfb_mesh *m, char *err, size_t errlen);
/* Read from five in-memory files (for fuzzing); any may be NULL-length. */
int bfb_mesh_read_mem(const void *const data[5], const size_t len[5], bfb_mesh *m, char *err, size_t errlen);
/* Validate topology and compute geometry. */
int bfb_mesh_finish(bfb_mesh *m, char *err, size_t errlen);
int bfb_mesh_build_cell_points(bfb_mesh *m, char *err, size_t errlen);
void bfb_mesh_free(bfb_mesh *m);
int bfb_mesh_find_patch(const bfb_mesh *m, const char *name);

#endif
