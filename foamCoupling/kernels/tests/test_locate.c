/* test_locate.c -- O(1) box location and the face-based walk with fallback. */
#include "bfbLocate.h"
#include "bfbTestAssert.h"

#include <stdlib.h>
#include <string.h>

static unsigned long long rng_state = 0xD1B54A32D192ED03ULL;
static double urand(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* A quasi-3D mesh like the paper's: 0.5 mm cells, 6 x 10 x 2. */
static const bfb_box_mesh BOX = {{-1.5e-3, 0.0, -0.5e-3}, {0.5e-3, 0.5e-3, 0.5e-3}, {6, 10, 2}};

static void test_box(void)
{
    CHECK(bfb_box_mesh_check(&BOX) == BFB_OK);
    CHECK(bfb_box_mesh_n_cells(&BOX) == 120);
    double x[3] = {-1.5e-3 + 0.75e-3, 2.25e-3, 0.1e-3}; /* i = 1, j = 4, k = 1 */
    CHECK(bfb_box_mesh_locate(&BOX, x) == 1 + 6 * (4 + 10 * 1));
    double lo[3], hi[3];
    bfb_box_mesh_cell_bounds(&BOX, 1 + 6 * (4 + 10 * 1), lo, hi);
    for (int a = 0; a < 3; ++a) CHECK(lo[a] <= x[a] && x[a] <= hi[a]);
    CHECK_CLOSE(hi[0] - lo[0], 0.5e-3, 1e-12, 0);
    /* On an interior face: the upper cell. */
    double xf[3] = {-1.0e-3, 0.25e-3, -0.25e-3};
    CHECK(bfb_box_mesh_locate(&BOX, xf) == 1);
    /* On the minimum and maximum boundary: inside (first / last cell). */
    double xmin[3] = {-1.5e-3, 0.0, -0.5e-3}, xmax[3] = {1.5e-3, 5e-3, 0.5e-3};
    CHECK(bfb_box_mesh_locate(&BOX, xmin) == 0);
    CHECK(bfb_box_mesh_locate(&BOX, xmax) == 119);
    /* Outside and NaN. */
    double xo[3] = {1.6e-3, 1e-3, 0}, xn[3] = {NAN, 1e-3, 0}, xb[3] = {0, -1e-12, 0};
    CHECK(bfb_box_mesh_locate(&BOX, xo) == -1);
    CHECK(bfb_box_mesh_locate(&BOX, xn) == -1);
    CHECK(bfb_box_mesh_locate(&BOX, xb) == -1);
    bfb_box_mesh bad = BOX;
    bad.spacing[1] = 0.0;
    CHECK(bfb_box_mesh_check(&bad) == BFB_EINVAL);
    bad = BOX;
    bad.n[2] = 0;
    CHECK(bfb_box_mesh_check(&bad) == BFB_EINVAL);
}

static void test_poly_structure(const bfb_poly_mesh *m)
{
    /* Counts: internal 5*10*2 + 6*9*2 + 6*10*1 = 100 + 108 + 60 = 268,
     * boundary 2*(10*2 + 6*2 + 6*10) = 184. */
    CHECK(m->n_cells == 120);
    CHECK(m->n_internal_faces == 268);
    CHECK(m->n_faces == 268 + 184);
    for (bfb_label f = 0; f < m->n_internal_faces; ++f) {
        CHECK(m->owner[f] < m->neighbour[f]);
        if (f > 0) /* upper-triangular order */
            CHECK(m->owner[f - 1] < m->owner[f] ||
                  (m->owner[f - 1] == m->owner[f] && m->neighbour[f - 1] < m->neighbour[f]));
    }
    /* Every cell has 6 faces and is closed: sum of outward area vectors = 0. */
    for (bfb_label c = 0; c < m->n_cells; ++c) {
        CHECK(m->cell_face_offsets[c + 1] - m->cell_face_offsets[c] == 6);
        double s[3] = {0, 0, 0};
        for (bfb_label k = m->cell_face_offsets[c]; k < m->cell_face_offsets[c + 1]; ++k) {
            bfb_label f = m->cell_faces[k];
            double sg = m->owner[f] == c ? 1.0 : -1.0;
            for (int a = 0; a < 3; ++a) s[a] += sg * m->face_areas[3 * f + a];
        }
        for (int a = 0; a < 3; ++a) CHECK(fabs(s[a]) < 1e-20);
        CHECK(bfb_poly_mesh_point_in_cell(m, c, m->cell_centres + 3 * c, 0.0));
        CHECK(!bfb_poly_mesh_point_in_cell(m, c, m->cell_centres + 3 * ((c + 1) % m->n_cells), 0.0));
    }
    CHECK(!bfb_poly_mesh_point_in_cell(m, -1, m->cell_centres, 0.0));
    /* Rebuilding the cell->face lists from owner/neighbour reproduces them. */
    bfb_label *off = malloc((m->n_cells + 1) * sizeof *off);
    bfb_label *cf = malloc((m->n_faces + m->n_internal_faces) * sizeof *cf);
    CHECK(bfb_poly_mesh_build_cell_faces(m->n_cells, m->n_faces, m->n_internal_faces, m->owner,
                                         m->neighbour, off, cf) == BFB_OK);
    CHECK(memcmp(off, m->cell_face_offsets, (m->n_cells + 1) * sizeof *off) == 0);
    CHECK(memcmp(cf, m->cell_faces, (m->n_faces + m->n_internal_faces) * sizeof *cf) == 0);
    bfb_label badown[1] = {5};
    CHECK(bfb_poly_mesh_build_cell_faces(2, 1, 0, badown, NULL, off, cf) == BFB_EINVAL);
    free(off);
    free(cf);
}

static void test_walk(const bfb_poly_mesh *m)
{
    /* From cell 0 to every cell centre: the walk finds the box cell without
     * fallback, in at most the Manhattan distance + 1 steps. */
    for (bfb_label c = 0; c < m->n_cells; ++c) {
        bfb_locate_info info;
        bfb_label got = bfb_poly_mesh_locate(m, m->cell_centres + 3 * c, 0, 1e-15, 0, &info);
        CHECK(got == c);
        CHECK(!info.used_fallback);
        int i = c % 6, j = (c / 6) % 10, k = c / 60;
        CHECK(info.n_steps <= i + j + k + 1);
    }
    /* Particles moving a few cells per step along random trajectories. */
    enum { NP = 200, NSTEP = 25 };
    double x[3 * NP], vel[3 * NP];
    bfb_label cell[NP];
    for (int p = 0; p < NP; ++p) {
        for (int a = 0; a < 3; ++a) {
            double lo = BOX.origin[a], L = BOX.n[a] * BOX.spacing[a];
            x[3 * p + a] = lo + L * (0.05 + 0.9 * urand());
            vel[3 * p + a] = (urand() - 0.5) * 3.0 * BOX.spacing[a]; /* up to 1.5 cells/step */
        }
        cell[p] = -1; /* first call: no previous cell -> brute force */
    }
    size_t steps = 0, fb = 0;
    CHECK(bfb_poly_mesh_locate_particles(m, NP, x, cell, 1e-15, &steps, &fb) == 0);
    CHECK(fb == NP);
    size_t total_steps = 0, total_fb = 0, n_moves = 0;
    for (int s = 0; s < NSTEP; ++s) {
        for (int p = 0; p < NP; ++p)
            for (int a = 0; a < 3; ++a) {
                double lo = BOX.origin[a], hi = lo + BOX.n[a] * BOX.spacing[a];
                double y = x[3 * p + a] + vel[3 * p + a];
                if (y < lo || y > hi) { /* reflect at walls, staying inside */
                    vel[3 * p + a] = -vel[3 * p + a];
                    y = x[3 * p + a] + vel[3 * p + a];
                    if (y < lo || y > hi) y = x[3 * p + a]; /* thin axis: stay */
                }
                x[3 * p + a] = y;
            }
        CHECK(bfb_poly_mesh_locate_particles(m, NP, x, cell, 1e-15, &steps, &fb) == 0);
        total_steps += steps;
        total_fb += fb;
        n_moves += NP;
        for (int p = 0; p < NP; ++p) {
            /* Agrees with the O(1) box location except for points exactly
             * on a face, where either neighbour is correct. */
            bfb_label ref = bfb_box_mesh_locate(&BOX, x + 3 * p);
            CHECK(cell[p] == ref || bfb_poly_mesh_point_in_cell(m, cell[p], x + 3 * p, 1e-15));
        }
    }
    CHECK(total_fb == 0);
    double mean = (double)total_steps / (double)n_moves;
    CHECK(mean < 4.0);
    printf("walk: %.2f cells visited per located particle, %zu fallbacks\n", mean, total_fb);

    /* Outside the domain: the walk hits the boundary, brute force says -1. */
    double xo[3] = {10e-3, 1e-3, 0};
    bfb_locate_info info;
    CHECK(bfb_poly_mesh_locate(m, xo, 3, 1e-15, 0, &info) == -1);
    CHECK(info.used_fallback == 1);
    /* Invalid start cell: brute force finds it. */
    CHECK(bfb_poly_mesh_locate(m, m->cell_centres + 3 * 77, 1000, 1e-15, 0, &info) == 77);
    CHECK(info.used_fallback == 1);
    /* A too-small step budget falls back but still finds the cell. */
    CHECK(bfb_poly_mesh_locate(m, m->cell_centres + 3 * 119, 0, 1e-15, 2, &info) == 119);
    CHECK(info.used_fallback == 1 && info.n_steps == 2);
    /* Callback form. */
    bfb_poly_locator L = {m, 1e-15};
    CHECK(bfb_locate_fn_poly(m->cell_centres + 3 * 50, 49, &L) == 50);
    CHECK(bfb_locate_fn_box(m->cell_centres + 3 * 50, -1, (void *)&BOX) == 50);
}

/* The walk on non-orthogonal cells: the box mesh under the affine map
 * y' = A y with A = [[1, 0.6, 0], [0, 1, 0], [0.2, 0, 1.3]] (planar faces,
 * convex parallelepiped cells).  Points map with A, area vectors with
 * det(A) A^-T; the cell of A y is the box cell of y. */
static void test_sheared(const bfb_poly_mesh *m0)
{
    const double A[3][3] = {{1, 0.6, 0}, {0, 1, 0}, {0.2, 0, 1.3}};
    /* det = 1*(1*1.3) - 0.6*(0*1.3 - 0*0.2) = 1.3; cofactor matrix C = det A^-T: */
    const double C[3][3] = {{1.3, 0.0, -0.2}, {-0.78, 1.3, 0.12}, {0.0, 0.0, 1.0}};
    bfb_poly_mesh m = *m0;
    size_t nf = (size_t)m0->n_faces, nc = (size_t)m0->n_cells;
    double *Cf = malloc(3 * nf * sizeof *Cf), *Sf = malloc(3 * nf * sizeof *Sf);
    double *Cc = malloc(3 * nc * sizeof *Cc);
    for (size_t f = 0; f < nf; ++f)
        for (int a = 0; a < 3; ++a) {
            Cf[3 * f + a] = Sf[3 * f + a] = 0.0;
            for (int b = 0; b < 3; ++b) {
                Cf[3 * f + a] += A[a][b] * m0->face_centres[3 * f + b];
                Sf[3 * f + a] += C[a][b] * m0->face_areas[3 * f + b];
            }
        }
    for (size_t c = 0; c < nc; ++c)
        for (int a = 0; a < 3; ++a) {
            Cc[3 * c + a] = 0.0;
            for (int b = 0; b < 3; ++b) Cc[3 * c + a] += A[a][b] * m0->cell_centres[3 * c + b];
        }
    m.face_centres = Cf;
    m.face_areas = Sf;
    m.cell_centres = Cc;
    /* cofactor check: C A^T = det I */
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += C[a][k] * A[b][k];
            CHECK(fabs(s - (a == b ? 1.3 : 0.0)) < 1e-14);
        }
    bfb_label prev = 0;
    int fallbacks = 0;
    for (int t = 0; t < 500; ++t) {
        double y[3], x[3];
        for (int a = 0; a < 3; ++a)
            y[a] = BOX.origin[a] + BOX.n[a] * BOX.spacing[a] * (0.001 + 0.998 * urand());
        for (int a = 0; a < 3; ++a) x[a] = A[a][0] * y[0] + A[a][1] * y[1] + A[a][2] * y[2];
        bfb_locate_info info;
        bfb_label got = bfb_poly_mesh_locate(&m, x, prev, 1e-15, 0, &info);
        bfb_label ref = bfb_box_mesh_locate(&BOX, y);
        CHECK(got == ref || bfb_poly_mesh_point_in_cell(&m, got, x, 1e-15));
        fallbacks += info.used_fallback;
        prev = got;
    }
    CHECK(fallbacks == 0);
    free(Cf);
    free(Sf);
    free(Cc);
}

int main(void)
{
    test_box();
    bfb_poly_mesh_owned pm;
    CHECK(bfb_poly_mesh_from_box(&BOX, &pm) == BFB_OK);
    test_poly_structure(&pm.mesh);
    test_walk(&pm.mesh);
    test_sheared(&pm.mesh);
    bfb_poly_mesh_owned_free(&pm);
    CHECK(pm.storage == NULL);
    bfb_box_mesh bad = BOX;
    bad.n[0] = -1;
    CHECK(bfb_poly_mesh_from_box(&bad, &pm) == BFB_EINVAL);
    return bfb_test_report("coupling_locate");
}
