/* libFuzzer target for the OpenFOAM parser and the mesh checks.
 * The first byte selects the target: a field file (scalar or vector), or a
 * whole polyMesh whose five files are split out of the input at "\x01" bytes.
 * The harness only asserts the contract: return 0 or -1 with a message, never
 * crash or read out of bounds (AddressSanitizer/UBSan check that). */
#include "foamio.h"
#include "label.h"
#include "mesh.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A mesh recognised as a structured grid must label by runs exactly as the general path. */
static void check_grid(long n, const int32_t *lo, const int32_t *la, const int32_t *ld, const double *eps, long nl,
                       const int32_t *lab)
{
    bfb_grid g;
    if (bfb_grid_detect(n, lo, la, ld, &g) != 1) return;
    int32_t *l2 = malloc(sizeof(int32_t) * (size_t)n), *w2 = malloc(sizeof(int32_t) * (size_t)n);
    if (l2 && w2 && (bfb_label_grid(&g, eps, 0.8, NULL, l2, w2) != nl || memcmp(l2, lab, sizeof(int32_t) * (size_t)n)))
        abort();
    free(l2); free(w2);
    bfb_grid_free(&g);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    /* selector byte: target = b % 3; expected cell count 6 for b < 3 (the seed
     * meshes have 6 cells), otherwise (b / 3) % 16; an odd b / 48: a scalar field is
     * read with the fraction range [0, 1] (round-off within 1e-6 clipped) */
    int mode = data[0] % 3;
    long n = data[0] < 3 ? 6 : (data[0] / 3) % 16;
    int ranged = mode == 0 && (data[0] / 48) % 2;
    data++; size--;
    if (mode < 2) {
        foam_stream s;
        if (foam_open_mem(&s, "fuzz", data, size) < 0) return 0;
        double *v = NULL;
        int ncomp = mode == 0 ? 1 : 3;
        foam_range rg = {"fraction", "", 0, 1, 0, 0, 1e-6, 0, 0};
        if (ranged) s.range = &rg;
        int r = foam_read_field_stream(&s, ncomp, n, &v);
        if (r < 0 && s.err[0] == 0) abort();       /* every error has a message */
        if (r == 0) { volatile double x = 0; for (long i = 0; i < n * ncomp; i++) x += v[i]; (void)x; }
        if (r == 0 && ranged)                       /* a ranged read returns only values in range */
            for (long i = 0; i < n; i++) if (!(v[i] >= 0 && v[i] <= 1)) abort();
        free(v);
        foam_close(&s);
        return 0;
    }
    const void *parts[5];
    size_t lens[5];
    size_t start = 0;
    for (int k = 0; k < 5; k++) {
        size_t end = start;
        while (end < size && (k == 4 || data[end] != 1)) end++;
        parts[k] = data + start;
        lens[k] = end - start;
        start = end < size ? end + 1 : size;
    }
    bfb_mesh m;
    char err[1024] = "";
    int r = bfb_mesh_read_mem(parts, lens, &m, err, sizeof err);
    if (r < 0 && err[0] == 0) abort();
    if (r == 0) {
        /* the topology builders and both labellings on whatever mesh parsed */
        char e2[256];
        double *eps = malloc(sizeof(double) * (size_t)m.ncells);
        uint8_t *mask = malloc((size_t)m.ncells);
        int32_t *lab = malloc(sizeof(int32_t) * (size_t)m.ncells), *w = malloc(sizeof(int32_t) * (size_t)m.ncells);
        for (long c = 0; c < m.ncells; c++) eps[c] = (c * 7919 % 5) > 1 ? 0.9 : 0.5;
        int32_t *lo, *la;
        if (bfb_lower_from_faces(m.ncells, m.ninternal, m.owner, m.neighbour, &lo, &la) == 0) {
            long nl = bfb_label_lower(m.ncells, lo, la, NULL, eps, 0.8, mask, lab, w);
            check_grid(m.ncells, lo, la, NULL, eps, nl, lab);
            free(lo); free(la);
        }
        int32_t *ld;
        if (bfb_mesh_build_cell_points(&m, e2, sizeof e2) == 0 &&
            bfb_lower_from_points(m.ncells, m.npoints, m.cp_off, m.cp_pts, &lo, &la, &ld) == 0) {
            long nl = bfb_label_lower(m.ncells, lo, la, ld, eps, 0.8, mask, lab, w);
            check_grid(m.ncells, lo, la, ld, eps, nl, lab);
            free(lo); free(la); free(ld);
        }
        free(eps); free(mask); free(lab); free(w);
    }
    bfb_mesh_free(&m);
    return 0;
}
