/* Unit tests of the C core: parser corner cases, OpenFOAM geometry of single
 * cells, labelling (the paper's Fig. 1 from every seed) and the correlations. */
#define _POSIX_C_SOURCE 200809L
#include "correlations.h"
#include "foamio.h"
#include "label.h"
#include "mesh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int failures = 0;
#define CHECK(cond, ...) do { if (!(cond)) { failures++; printf("FAIL %s:%d: ", __FILE__, __LINE__); printf(__VA_ARGS__); printf("\n"); } } while (0)

static int field_from(const char *text, int ncomp, long n, double **out, char *err)
{
    foam_stream s;
    foam_open_mem(&s, "mem", text, strlen(text));
    int r = foam_read_field_stream(&s, ncomp, n, out);
    snprintf(err, FOAM_ERRLEN, "%s", s.err);
    foam_close(&s);
    return r;
}

static void test_parser(void)
{
    char err[FOAM_ERRLEN];
    double *v = NULL;
    /* odd spacing, comments everywhere, uniform-list shorthand */
    const char *a =
        "/* banner */ FoamFile{version 2.0;format   ascii ;class volScalarField;// c\n object\tvoidfraction;}\n"
        "dimensions [0 0 0 0 0 0 0];\n internalField nonuniform List<scalar> 4{0.25};\n"
        "boundaryField { inlet { type fixedValue; value nonuniform List<scalar> 2(1 2); } walls{type zeroGradient;} }\n";
    CHECK(field_from(a, 1, 4, &v, err) == 0, "uniform list shorthand: %s", err);
    if (v) CHECK(v[0] == 0.25 && v[3] == 0.25, "values %g %g", v[0], v[3]);
    free(v); v = NULL;
    const char *b = "FoamFile\n{\n format ascii; class volVectorField; }\ninternalField uniform (1 2 3);\n";
    CHECK(field_from(b, 3, 2, &v, err) == 0, "uniform vector: %s", err);
    if (v) CHECK(v[3] == 1 && v[5] == 3, "vector values");
    free(v); v = NULL;
    const char *c = "FoamFile { format ascii; class volScalarField; }\ninternalField nonuniform List<scalar> 3(0.1 nan 0.3);\n";
    CHECK(field_from(c, 1, 3, &v, err) < 0 && strstr(err, "non-finite") && strstr(err, "mem:2"), "NaN error: %s", err);
    const char *d = "FoamFile { format ascii; class volScalarField; }\ninternalField nonuniform List<scalar> 3(0.1 0.2);\n";
    CHECK(field_from(d, 1, 3, &v, err) < 0 && strstr(err, "expected a number"), "short list: %s", err);
    const char *e = "FoamFile { format ascii; class volScalarField; }\ninternalField nonuniform List<scalar> 5(0.1 0.2 0.3 0.4 0.5);\n";
    CHECK(field_from(e, 1, 3, &v, err) < 0 && strstr(err, "expected 3"), "length mismatch: %s", err);
    const char *f = "FoamFile { format ascii; class volScalarField; }\ninternalField nonuniform List<scalar> 2(0.1 0.2";
    CHECK(field_from(f, 1, 2, &v, err) < 0 && strstr(err, "end of file"), "truncated: %s", err);
    const char *g = "FoamFile { format ascii; class volVectorField; }\ninternalField uniform 0;\n";
    CHECK(field_from(g, 1, 2, &v, err) < 0 && strstr(err, "class is 'volVectorField'"), "wrong class: %s", err);
    const char *h = "internalField uniform 0;\n";
    CHECK(field_from(h, 1, 2, &v, err) < 0 && strstr(err, "FoamFile"), "no header: %s", err);
    /* binary with an embedded ")" and newline byte in the data */
    unsigned char bin[512];
    const char *hd = "FoamFile { format binary; class volScalarField; arch \"LSB;label=32;scalar=64\"; }\n"
                     "internalField nonuniform List<scalar> 2\n(";
    size_t k = strlen(hd);
    memcpy(bin, hd, k);
    double vals[2];
    unsigned char raw[16] = {0x29, 0x0a, 0, 0, 0, 0, 0xe0, 0x3f, 0x0a, 0x29, 0, 0, 0, 0, 0xe0, 0x3f};
    memcpy(vals, raw, 16);
    memcpy(bin + k, raw, 16); k += 16;
    memcpy(bin + k, ");\n", 3); k += 3;
    foam_stream s;
    foam_open_mem(&s, "bin", bin, k);
    int r = foam_read_field_stream(&s, 1, 2, &v);
    CHECK(r == 0, "binary: %s", s.err);
    if (r == 0) CHECK(v[0] == vals[0] && v[1] == vals[1], "binary values");
    foam_close(&s);
    free(v); v = NULL;
    foam_open_mem(&s, "bin", bin, k - 5);   /* cut inside the data */
    CHECK(foam_read_field_stream(&s, 1, 2, &v) < 0 && strstr(s.err, "truncated"), "binary truncated: %s", s.err);
    foam_close(&s);
}

static int ranged_from(const void *text, size_t len, long n, foam_range *rg, double **out, char *err)
{
    foam_stream s;
    foam_open_mem(&s, "mem", text, len);
    s.range = rg;
    rg->n_clipped = 0; rg->worst_clip = 0;
    int r = foam_read_field_stream(&s, 1, n, out);
    snprintf(err, FOAM_ERRLEN, "%s", s.err);
    foam_close(&s);
    return r;
}

/* foam_range: values checked as parsed, round-off clipped onto closed ends only. */
static void test_ranges(void)
{
    char err[FOAM_ERRLEN];
    double *v = NULL;
    foam_range frac = {"gas fraction", "", 0, 1, 0, 0, 1e-6, 0, 0};
    const char *a = "FoamFile { format ascii; class volScalarField; }\n"
                    "internalField nonuniform List<scalar> 4(1.0000005 -4e-7 0.5\n1.5);\n";
    CHECK(ranged_from(a, strlen(a), 4, &frac, &v, err) < 0 && strstr(err, "mem:3 (byte 109): cell 3: gas fraction 1.5")
          && strstr(err, "[0, 1]"), "1.5 refused with line, byte, cell, range: %s", err);
    const char *b = "FoamFile { format ascii; class volScalarField; }\n"
                    "internalField nonuniform List<scalar> 4(1.0000005 -4e-7 0.5 1);\n";
    CHECK(ranged_from(b, strlen(b), 4, &frac, &v, err) == 0 && frac.n_clipped == 2 && v[0] == 1 && v[1] == 0
          && fabs(frac.worst_clip - 5e-7) < 1e-12, "round-off clipped: %ld, worst %g (%s)", frac.n_clipped,
          frac.worst_clip, err);
    free(v); v = NULL;
    const char *c = "FoamFile { format ascii; class volScalarField; }\ninternalField uniform 1.1;\n";
    CHECK(ranged_from(c, strlen(c), 3, &frac, &v, err) < 0 && strstr(err, "uniform gas fraction 1.1 (every cell)"),
          "uniform refused: %s", err);
    foam_range temp = {"temperature", "K", 0, 1e4, 1, 0, 0, 0, 0};
    const char *d = "FoamFile { format ascii; class volScalarField; }\ninternalField nonuniform List<scalar> 2(300 0);\n";
    CHECK(ranged_from(d, strlen(d), 2, &temp, &v, err) < 0 && strstr(err, "cell 1: temperature 0")
          && strstr(err, "(0, 10000] K"), "open end: 0 K refused: %s", err);
    const char *e = "FoamFile { format ascii; class volScalarField; }\n"
                    "internalField nonuniform List<scalar> 2(300 1e-300);\n";
    CHECK(ranged_from(e, strlen(e), 2, &temp, &v, err) == 0 && temp.n_clipped == 0, "open end: 1e-300 K kept: %s", err);
    free(v); v = NULL;
    /* binary: the byte offset of the value */
    unsigned char bin[512];
    const char *hd = "FoamFile { format binary; class volScalarField; arch \"LSB;label=32;scalar=64\"; }\n"
                     "internalField nonuniform List<scalar> 3\n(";
    size_t k = strlen(hd);
    memcpy(bin, hd, k);
    double vals[3] = {0.5, -0.25, NAN};
    memcpy(bin + k, vals, 24);
    memcpy(bin + k + 24, ");\n", 3);
    char want[64];
    snprintf(want, sizeof want, "mem: byte %zu: cell 1: gas fraction -0.25", k + 8);
    CHECK(ranged_from(bin, k + 27, 3, &frac, &v, err) < 0 && strstr(err, want), "binary: %s (want %s)", err, want);
    vals[1] = 0.25;
    memcpy(bin + k, vals, 24);
    snprintf(want, sizeof want, "mem: byte %zu: cell 2: non-finite value 'nan'", k + 16);
    CHECK(ranged_from(bin, k + 27, 3, &frac, &v, err) < 0 && strstr(err, want) && strstr(err, "[0, 1]"),
          "binary NaN with the range: %s", err);
}

/* A unit hex [0,1]^3 as a polyMesh with one cell, and a tetrahedron. */
static void test_geometry(void)
{
    char err[1024];
    const char *pts = "FoamFile{format ascii;class vectorField;}\n8((0 0 0)(2 0 0)(2 1 0)(0 1 0)(0 0 3)(2 0 3)(2 1 3)(0 1 3))";
    const char *fcs = "FoamFile{format ascii;class faceList;}\n6(4(0 3 2 1)4(4 5 6 7)4(0 1 5 4)4(3 7 6 2)4(0 4 7 3)4(1 2 6 5))";
    const char *own = "FoamFile{format ascii;class labelList;}\n6{0}";
    const char *nei = "FoamFile{format ascii;class labelList;}\n0()";
    const char *bnd = "FoamFile{format ascii;class polyBoundaryMesh;}\n1(walls{type wall; inGroups List<word> 1(wall); nFaces 6; startFace 0;})";
    const void *data[5] = {pts, fcs, own, nei, bnd};
    size_t len[5] = {strlen(pts), strlen(fcs), strlen(own), strlen(nei), strlen(bnd)};
    bfb_mesh m;
    int r = bfb_mesh_read_mem(data, len, &m, err, sizeof err);
    CHECK(r == 0, "hex mesh: %s", err);
    if (r == 0) {
        CHECK(fabs(m.cell_vol[0] - 6) < 1e-12, "hex volume %g", m.cell_vol[0]);
        CHECK(fabs(m.cell_ctr[0] - 1) < 1e-12 && fabs(m.cell_ctr[1] - 0.5) < 1e-12 && fabs(m.cell_ctr[2] - 1.5) < 1e-12, "hex centre");
    }
    bfb_mesh_free(&m);
    const char *tp = "FoamFile{format ascii;class vectorField;}\n4((0 0 0)(1 0 0)(0 1 0)(0 0 1))";
    const char *tf = "FoamFile{format ascii;class faceCompactList;}\n5(0 3 6 9 12)\n12(0 2 1 0 1 3 0 3 2 1 2 3)";
    const char *to = "FoamFile{format ascii;class labelList;}\n4(0 0 0 0)";
    const char *tb = "FoamFile{format ascii;class polyBoundaryMesh;}\n1(w{type wall; nFaces 4; startFace 0;})";
    const void *d2[5] = {tp, tf, to, nei, tb};
    size_t l2[5] = {strlen(tp), strlen(tf), strlen(to), strlen(nei), strlen(tb)};
    r = bfb_mesh_read_mem(d2, l2, &m, err, sizeof err);
    CHECK(r == 0, "tet mesh: %s", err);
    if (r == 0) {
        CHECK(fabs(m.cell_vol[0] - 1.0 / 6) < 1e-14, "tet volume %g", m.cell_vol[0]);
        CHECK(fabs(m.cell_ctr[0] - 0.25) < 1e-14 && fabs(m.cell_ctr[2] - 0.25) < 1e-14, "tet centre");
    }
    bfb_mesh_free(&m);
    /* inverted face orientation gives a negative volume: clear error */
    const char *tfi = "FoamFile{format ascii;class faceCompactList;}\n5(0 3 6 9 12)\n12(0 1 2 0 3 1 0 2 3 1 3 2)";
    const void *d3[5] = {tp, tfi, to, nei, tb};
    size_t l3[5] = {strlen(tp), strlen(tfi), strlen(to), strlen(nei), strlen(tb)};
    CHECK(bfb_mesh_read_mem(d3, l3, &m, err, sizeof err) < 0 && strstr(err, "non-positive volume"), "inverted: %s", err);
    bfb_mesh_free(&m);
}

/* Fig. 1: 8 columns x 11 rows, cells numbered 1..88 row by row. */
static void test_fig1(void)
{
    const int nx = 8, ny = 11, n = nx * ny;
    const int bub[11] = {35, 36, 37, 43, 44, 45, 51, 52, 53, 28, 20};
    uint8_t mask[88] = {0};
    for (int i = 0; i < 11; i++) mask[bub[i] - 1] = 1;
    /* 8-neighbour adjacency (the paper's stencil) and face adjacency */
    for (int stencil = 0; stencil < 2; stencil++) {
        int32_t off[89], adj[88 * 8];
        int k = 0;
        off[0] = 0;
        for (int c = 0; c < n; c++) {
            int x = c % nx, y = c / nx;
            for (int dy = -1; dy <= 1; dy++) for (int dx = -1; dx <= 1; dx++) {
                if (!dx && !dy) continue;
                if (stencil == 1 && dx && dy) continue;
                int X = x + dx, Y = y + dy;
                if (X < 0 || Y < 0 || X >= nx || Y >= ny) continue;
                adj[k++] = Y * nx + X;
            }
            off[c + 1] = k;
        }
        int32_t out[88];
        uint8_t vis[88];
        for (int s = 0; s < 11; s++) {
            long m = bfb_bubble_from_seed(n, off, adj, mask, bub[s] - 1, out, vis);
            CHECK(m == 11, "seed %d stencil %d: %ld cells", bub[s], stencil, m);
            for (int i = 0; i < 11; i++) CHECK(vis[bub[i] - 1], "seed %d misses cell %d", bub[s], bub[i]);
        }
        /* the first ring from 44 is exactly the paper's first iteration */
        if (stencil == 0) {
            long m = bfb_bubble_from_seed(n, off, adj, mask, 43, out, vis);
            int ring[9] = {0};
            for (int i = 0; i < 9 && i < m; i++) ring[i] = out[i] + 1;
            int want[9] = {44, 35, 36, 37, 43, 45, 51, 52, 53};
            for (int i = 0; i < 9; i++) CHECK(ring[i] == want[i], "first iteration cell %d: %d", i, ring[i]);
            CHECK(m == 11 && out[9] + 1 == 28 && out[10] + 1 == 20, "iterations 2 and 3 add 28 then 20");
        }
    }
    /* union-find on the face graph of the same grid */
    int32_t own[200], nei[200];
    long nf = 0;
    for (int c = 0; c < n; c++) {
        int x = c % nx, y = c / nx;
        if (x + 1 < nx) { own[nf] = c; nei[nf++] = c + 1; }
        if (y + 1 < ny) { own[nf] = c; nei[nf++] = c + nx; }
    }
    int32_t lab[88], work[88];
    long nc = bfb_label_faces(n, nf, own, nei, mask, lab, work);
    CHECK(nc == 1, "union-find components %ld", nc);
    for (int c = 0; c < n; c++) CHECK((lab[c] == 0) == (mask[c] != 0), "label of cell %d", c + 1);
}

/* The fast raster labelling (bfb_label_lower) against the reference unions,
 * on random masks over a 3-D grid whose faces are listed in shuffled order. */
static void test_lower_vs_reference(void)
{
    const int nx = 17, ny = 13, nz = 11;
    const long n = (long)nx * ny * nz, npt = (long)(nx + 1) * (ny + 1) * (nz + 1);
    int32_t *own = malloc(sizeof(int32_t) * 3 * n), *nei = malloc(sizeof(int32_t) * 3 * n);
    int32_t *cpo = malloc(sizeof(int32_t) * (n + 1)), *cpp = malloc(sizeof(int32_t) * 8 * n);
    long nf = 0;
    for (long c = 0; c < n; c++) {
        int i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
        if (i + 1 < nx) { own[nf] = c; nei[nf++] = c + 1; }
        if (j + 1 < ny) { own[nf] = c; nei[nf++] = c + nx; }
        if (k + 1 < nz) { own[nf] = c; nei[nf++] = c + nx * ny; }
        long b = i + (nx + 1) * (j + (ny + 1) * (long)k);
        long d[8] = {0, 1, nx + 1, nx + 2, (nx + 1) * (ny + 1), (nx + 1) * (ny + 1) + 1,
                     (nx + 1) * (ny + 2), (nx + 1) * (ny + 2) + 1};
        cpo[c] = 8 * c;
        for (int q = 0; q < 8; q++) cpp[8 * c + q] = (int32_t)(b + d[q]);
    }
    cpo[n] = 8 * n;
    srand(42);
    for (long f = nf - 1; f > 0; f--) {      /* any face order, either orientation */
        long g = rand() % (f + 1);
        int32_t a = own[f], b = nei[f];
        own[f] = own[g]; nei[f] = nei[g]; own[g] = a; nei[g] = b;
        if (rand() & 1) { a = own[f]; own[f] = nei[f]; nei[f] = a; }
    }
    int32_t *lf, *la, *pf, *pa, *pd, *ro, *rp;
    CHECK(bfb_lower_from_faces(n, nf, own, nei, &lf, &la) == 0, "lower from faces");
    CHECK(bfb_reduce_cell_points(n, npt, cpo, cpp, &ro, &rp) == 0, "reduce points");
    CHECK(ro[n] == 8 * n, "a 3-D grid has no redundant points (%d)", ro[n]);
    CHECK(bfb_lower_from_points(n, npt, cpo, cpp, &pf, &pa, &pd) == 0, "lower from points");
    long ndom = 0;
    for (long c = 0; c < n; c++) ndom += pd[c] >= 0;
    /* every cell with a cell beneath it (k > 0) has that one as its dominator;
     * in the bottom layer the cell in front (j > 0) dominates, as in 2-D */
    CHECK(ndom == (long)nx * ny * (nz - 1) + (long)nx * (ny - 1), "dominators %ld", ndom);
    for (long c = (long)nx * ny; c < n; c++) if (pd[c] != c - nx * ny) { CHECK(0, "dominator of %ld is %d", c, pd[c]); break; }
    CHECK(pf[n] + ndom == (nx - 1) * ny * nz + nx * (ny - 1) * nz + nx * ny * (nz - 1) + 2 * ((nx - 1) * (ny - 1) * nz +
          (nx - 1) * ny * (nz - 1) + nx * (ny - 1) * (nz - 1)) + 4 * (nx - 1) * (ny - 1) * (nz - 1),
          "26-neighbour pair count %d", pf[n]);
    double *eps = malloc(sizeof(double) * n);
    uint8_t *mask = malloc(n);
    int32_t *l1 = malloc(4 * n), *l2 = malloc(4 * n), *w = malloc(4 * n), *rep = malloc(4 * npt);
    for (int trial = 0; trial < 20; trial++) {
        double fill = 0.1 + 0.04 * trial;
        for (long c = 0; c < n; c++) eps[c] = (rand() / (double)RAND_MAX < fill) ? 0.9 : 0.5;
        long a = bfb_label_lower(n, lf, la, NULL, eps, 0.8, mask, l1, w);
        long b = bfb_label_faces(n, nf, own, nei, mask, l2, w);
        CHECK(a == b && !memcmp(l1, l2, 4 * n), "faces: fill %.2f: %ld vs %ld components", fill, a, b);
        a = bfb_label_lower(n, pf, pa, pd, eps, 0.8, mask, l1, w);
        b = bfb_label_points(n, npt, cpo, cpp, mask, l2, w, rep);
        CHECK(a == b && !memcmp(l1, l2, 4 * n), "points: fill %.2f: %ld vs %ld components", fill, a, b);
    }
    free(own); free(nei); free(cpo); free(cpp); free(lf); free(la); free(pf); free(pa); free(pd); free(ro); free(rp);
    free(eps); free(mask); free(l1); free(l2); free(w); free(rep);
}

/* Structured grids: recognised from the lower adjacency (faces listed in any
 * order), labelled by runs (bfb_label_grid) exactly as the reference unions;
 * a renumbered or incomplete grid is not recognised. */
static int grid_case(int nx, int ny, int nz, int perturb)
{
    const long n = (long)nx * ny * nz;
    const int px = nx + 1, py = ny + 1, pz = nz + 1;
    const long npt = (long)px * py * pz;
    int32_t *own = malloc(sizeof(int32_t) * 3 * n + 4), *nei = malloc(sizeof(int32_t) * 3 * n + 4);
    int32_t *cpo = malloc(sizeof(int32_t) * (n + 1)), *cpp = malloc(sizeof(int32_t) * 8 * n);
    int32_t *perm = malloc(sizeof(int32_t) * n);
    for (long c = 0; c < n; c++) perm[c] = (int32_t)c;
    if (perturb == 1 && n > 3) { perm[1] = 2; perm[2] = 1; }          /* two cells renumbered */
    long nf = 0;
    for (long c = 0; c < n; c++) {
        int i = c % nx, j = (c / nx) % ny, k = c / ((long)nx * ny);
        if (i + 1 < nx) { own[nf] = perm[c]; nei[nf++] = perm[c + 1]; }
        if (j + 1 < ny) { own[nf] = perm[c]; nei[nf++] = perm[c + nx]; }
        if (k + 1 < nz) { own[nf] = perm[c]; nei[nf++] = perm[c + (long)nx * ny]; }
        long b = i + (long)px * (j + (long)py * k);
        long d[8] = {0, 1, px, px + 1, (long)px * py, (long)px * py + 1, (long)px * py + px, (long)px * py + px + 1};
        cpo[perm[c]] = 0;
        for (int q = 0; q < 8; q++) cpp[8 * perm[c] + q] = (int32_t)(b + d[q]);
    }
    for (long c = 0; c <= n; c++) cpo[c] = (int32_t)(8 * c);
    if (perturb == 2 && nf > 0) nf--;                                    /* one face missing */
    srand(7);
    for (long f = nf - 1; f > 0; f--) {
        long g = rand() % (f + 1);
        int32_t a = own[f], b = nei[f];
        own[f] = own[g]; nei[f] = nei[g]; own[g] = a; nei[g] = b;
        if (rand() & 1) { a = own[f]; own[f] = nei[f]; nei[f] = a; }
    }
    int32_t *lf, *la, *ro, *rp, *pf, *pa, *pd;
    CHECK(bfb_lower_from_faces(n, nf, own, nei, &lf, &la) == 0, "lower from faces");
    CHECK(bfb_reduce_cell_points(n, npt, cpo, cpp, &ro, &rp) == 0, "reduce points");
    CHECK(bfb_lower_from_points(n, npt, ro, rp, &pf, &pa, &pd) == 0, "lower from points");
    bfb_grid gf, gp;
    int df = bfb_grid_detect(n, lf, la, NULL, &gf), dp = bfb_grid_detect(n, pf, pa, pd, &gp);
    double *eps = malloc(sizeof(double) * n);
    uint8_t *m1 = malloc(n), *m2 = malloc(n);
    int32_t *l1 = malloc(4 * n), *l2 = malloc(4 * n), *w = malloc(4 * n), *rep = malloc(4 * npt);
    int ok = 1;
    for (int trial = 0; trial < 12 && (df == 1 || dp == 1); trial++) {
        double fill = trial / 11.0;
        for (long c = 0; c < n; c++) eps[c] = (rand() / (double)RAND_MAX < fill) ? 0.9 : 0.5;
        for (long c = 0; c < n; c++) m2[c] = eps[c] > 0.8;
        if (df == 1) {
            long a = bfb_label_grid(&gf, eps, 0.8, m1, l1, w);
            long b = bfb_label_faces(n, nf, own, nei, m2, l2, w);
            if (!(a == b && !memcmp(l1, l2, 4 * n) && !memcmp(m1, m2, n))) ok = 0;
            CHECK(a == b && !memcmp(l1, l2, 4 * n) && !memcmp(m1, m2, n), "grid %dx%dx%d faces: fill %.2f: %ld vs %ld",
                  nx, ny, nz, fill, a, b);
        }
        if (dp == 1) {
            long a = bfb_label_grid(&gp, eps, 0.8, NULL, l1, w);
            long b = bfb_label_points(n, npt, cpo, cpp, m2, l2, w, rep);
            if (!(a == b && !memcmp(l1, l2, 4 * n))) ok = 0;
            CHECK(a == b && !memcmp(l1, l2, 4 * n), "grid %dx%dx%d points: fill %.2f: %ld vs %ld", nx, ny, nz, fill, a, b);
        }
    }
    /* renumbered: neither recognised; a face missing: the face graph not (the points still are a grid) */
    int res = perturb == 1 ? (df != 0 || dp != 0 ? -1 : 0)
            : perturb == 2 ? (df != 0 ? -1 : 0) : (df == 1 && dp == 1 ? ok : -1);
    if (df == 1) bfb_grid_free(&gf);
    if (dp == 1) bfb_grid_free(&gp);
    free(own); free(nei); free(cpo); free(cpp); free(perm); free(lf); free(la); free(ro); free(rp); free(pf); free(pa);
    free(pd); free(eps); free(m1); free(m2); free(l1); free(l2); free(w); free(rep);
    return res;
}

static void test_grid(void)
{
    /* one-cell-thick 2-D meshes (nz = 1) and 3-D blocks; rows shorter, equal
     * to and longer than a 64-bit word; single rows and columns */
    const int dims[][3] = {{1, 1, 1}, {5, 1, 1}, {1, 6, 1}, {3, 3, 1}, {64, 9, 1}, {65, 7, 1}, {130, 5, 1}, {63, 40, 1},
                           {17, 13, 11}, {4, 3, 5}, {1, 4, 5}, {7, 1, 6}, {66, 3, 4}, {2, 5, 3}};
    for (size_t t = 0; t < sizeof dims / sizeof dims[0]; t++) {
        int r = grid_case(dims[t][0], dims[t][1], dims[t][2], 0);
        CHECK(r == 1, "grid %dx%dx%d: recognised and labelled (%d)", dims[t][0], dims[t][1], dims[t][2], r);
    }
    CHECK(grid_case(17, 13, 11, 1) == 0, "renumbered grid not recognised");
    CHECK(grid_case(40, 30, 1, 1) == 0, "renumbered 2-D grid not recognised");
    CHECK(grid_case(17, 13, 11, 2) == 0, "grid with a face missing not recognised");
}

static void test_correlations(void)
{
    /* Wen-Yu (bfbFluidization.h, tested with it) for the paper's particle (125 um,
     * 1680 kg/m3) in a gas of round numbers, 0.35 kg/m3 and 3.2e-5 Pa s (a range check,
     * not the feed) */
    const double g = 9.81;
    double umf = bfb_umf_wenyu(125e-6, 0.35, 1680, 3.2e-5, g);
    CHECK(umf > 0.002 && umf < 0.02, "Wen-Yu U_mf %g", umf);
    /* Horio-Nonaka closed form against RK4 integration of the growth law */
    double U = 0.165, Umf = 0.01, A = 0.015 * 0.0005, Dt = sqrt(4 * A / M_PI);
    for (double z = 0.001; z < 0.1; z *= 2) {
        double a = bfb_horio_nonaka(z, U, Umf, A, Dt, g), b = bfb_horio_nonaka_ode(z, U, Umf, A, Dt, g, 20000);
        CHECK(fabs(a - b) < 1e-6 * b, "Horio-Nonaka z=%g: closed %g ode %g", z, a, b);
    }
    U = 0.5; Umf = 0.05; A = 0.3 * 0.3; Dt = 0.3;
    for (double z = 0.01; z < 2; z *= 2) {
        double a = bfb_horio_nonaka(z, U, Umf, A, Dt, g), b = bfb_horio_nonaka_ode(z, U, Umf, A, Dt, g, 20000);
        CHECK(fabs(a - b) < 1e-6 * b, "Horio-Nonaka (large bed) z=%g: closed %g ode %g", z, a, b);
    }
    CHECK(fabs(bfb_horio_nonaka(0, U, Umf, A, Dt, g) - 3.77 * (U - Umf) * (U - Umf) / g) < 1e-15, "D_b0");
    CHECK(isnan(bfb_horio_nonaka(0.1, 0.01, 0.02, A, Dt, g)), "U < U_mf gives NaN");
    double da = bfb_darton(0.2, 0.3, 0.05, 1e-4, g);
    CHECK(fabs(da - 0.54 * pow(0.25, 0.4) * pow(0.2 + 4 * 0.01, 0.8) * pow(g, -0.2)) < 1e-15, "Darton");
    CHECK(fabs(bfb_rise_velocity(0.01, g) - 0.711 * sqrt(g * 0.01)) < 1e-15, "Davidson rise velocity");
}

int main(void)
{
    test_parser();
    test_ranges();
    test_geometry();
    test_fig1();
    test_lower_vs_reference();
    test_grid();
    test_correlations();
    if (failures) { printf("%d failure(s)\n", failures); return 1; }
    printf("all core tests passed\n");
    return 0;
}
