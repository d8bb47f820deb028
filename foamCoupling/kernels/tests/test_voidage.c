/* test_voidage.c -- sphere quadrature, exact sphere-box volume, and the
 * centre / divided voidage models on constructed arrangements. */
#include "bfbVoidage.h"
#include "bfbTestAssert.h"

#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static double vsphere(double R) { return 4.0 / 3.0 * PI * R * R * R; }

/* Deterministic uniform random numbers in [0,1) (xorshift64*). */
static unsigned long long rng_state = 0x9E3779B97F4A7C15ULL;
static double urand(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static void test_quadrature(void)
{
    const double(*p)[3] = bfb_sphere_quadrature_points();
    const double *w = bfb_sphere_quadrature_weights();
    double sw = 0, m1[3] = {0, 0, 0}, m2[3] = {0, 0, 0}, m4 = 0, m22 = 0, m3 = 0, m11 = 0, m5 = 0;
    for (int k = 0; k < BFB_SPHERE_QUAD_NPOINTS; ++k) {
        double r2 = p[k][0] * p[k][0] + p[k][1] * p[k][1] + p[k][2] * p[k][2];
        CHECK(r2 < 1.0);
        for (int a = 0; a < 3; ++a) {
            CHECK(fabs(p[k][a]) > 0.2); /* no point on a symmetry plane */
            m1[a] += w[k] * p[k][a];
            m2[a] += w[k] * p[k][a] * p[k][a];
        }
        sw += w[k];
        m4 += w[k] * pow(p[k][0], 4);
        m22 += w[k] * p[k][0] * p[k][0] * p[k][1] * p[k][1];
        m3 += w[k] * p[k][0] * p[k][0] * p[k][0];
        m11 += w[k] * p[k][0] * p[k][1];
        m5 += w[k] * pow(p[k][0], 3) * p[k][1] * p[k][1];
        /* closed under sign flips and axis permutations */
        for (int sgn = 0; sgn < 8; ++sgn) {
            double q[3] = {(sgn & 1 ? -1 : 1) * p[k][1], (sgn & 2 ? -1 : 1) * p[k][2],
                           (sgn & 4 ? -1 : 1) * p[k][0]};
            int found = 0;
            for (int j = 0; j < BFB_SPHERE_QUAD_NPOINTS; ++j)
                if (p[j][0] == q[0] && p[j][1] == q[1] && p[j][2] == q[2]) found = 1;
            CHECK(found);
        }
    }
    /* Ball moments (normalised by the volume): <1> = 1, <x^2> = 1/5,
     * <x^4> = 3/35, <x^2 y^2> = 1/35, odd moments 0: exact to degree 5. */
    CHECK_REL(sw, 1.0, 1e-15);
    for (int a = 0; a < 3; ++a) {
        CHECK(fabs(m1[a]) < 1e-16);
        CHECK_REL(m2[a], 0.2, 1e-14);
    }
    CHECK_REL(m4, 3.0 / 35.0, 1e-14);
    CHECK_REL(m22, 1.0 / 35.0, 1e-14);
    CHECK(fabs(m3) < 1e-16 && fabs(m11) < 1e-16 && fabs(m5) < 1e-16);
}

static double box_vol(double cx, double cy, double cz, double R, double x0, double x1, double y0,
                      double y1, double z0, double z1)
{
    double c[3] = {cx, cy, cz}, lo[3] = {x0, y0, z0}, hi[3] = {x1, y1, z1};
    return bfb_sphere_box_volume(c, R, lo, hi);
}

static void test_sphere_box(void)
{
    const double R = 1.0, V = vsphere(1.0);
    /* Whole sphere; half, quarter, eighth space (cut planes through the centre). */
    CHECK_REL(box_vol(0, 0, 0, R, -2, 2, -2, 2, -2, 2), V, 1e-15);
    CHECK_REL(box_vol(0, 0, 0, R, 0, 2, -2, 2, -2, 2), V / 2, 1e-15);
    CHECK_REL(box_vol(0, 0, 0, R, -2, 0, 0, 2, -2, 2), V / 4, 1e-15);
    CHECK_REL(box_vol(0, 0, 0, R, -2, 0, 0, 2, -5, 0), V / 8, 1e-15);
    CHECK(box_vol(0, 0, 0, R, 1, 2, -2, 2, -2, 2) == 0.0);
    CHECK(box_vol(0, 0, 0, R, 0.8, 2, 0.8, 2, -2, 2) == 0.0); /* 0.8^2+0.8^2 > 1 */
    /* Cap of height R - h beyond the plane x = h: pi (R-h)^2 (2R+h)/3. */
    double hs[] = {-0.9, -0.3, 0.0, 0.25, 0.7, 0.99};
    for (int k = 0; k < 6; ++k) {
        double h = hs[k];
        CHECK_REL(box_vol(0, 0, 0, R, h, 3, -3, 3, -3, 3), PI * (R - h) * (R - h) * (2 * R + h) / 3,
                  1e-13);
        /* Half of that cap (y > 0), by symmetry. */
        CHECK_CLOSE(box_vol(0, 0, 0, R, h, 3, 0, 3, -3, 3),
                    0.5 * PI * (R - h) * (R - h) * (2 * R + h) / 3, 1e-13, 1e-15 * V);
    }
    /* Quarter of a cap: {x>h, y>0, z>0} is 1/4 of the cap beyond x = h.
     * (Small caps come out of a difference of O(V) terms: the accuracy is
     * round-off relative to the sphere volume, 1e-15 V.) */
    for (int k = 0; k < 6; ++k) {
        double h = hs[k];
        CHECK_CLOSE(box_vol(0, 0, 0, R, h, 3, 0, 3, 0, 3),
                    0.25 * PI * (R - h) * (R - h) * (2 * R + h) / 3, 1e-13, 1e-15 * V);
    }
    /* Random boxes: additivity under a random cut, translation invariance. */
    for (int t = 0; t < 200; ++t) {
        double c[3] = {urand() - 0.5, urand() - 0.5, urand() - 0.5};
        double Rr = 0.1 + urand();
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = -1.5 + 2.0 * urand();
            hi[a] = lo[a] + 0.05 + 1.5 * urand();
        }
        double v = bfb_sphere_box_volume(c, Rr, lo, hi);
        CHECK(v >= 0.0 && v <= vsphere(Rr) * (1 + 1e-15));
        /* split along a random axis at a random plane */
        int a = (int)(3 * urand());
        double s = lo[a] + (hi[a] - lo[a]) * urand();
        double hi1[3] = {hi[0], hi[1], hi[2]}, lo2[3] = {lo[0], lo[1], lo[2]};
        hi1[a] = s;
        lo2[a] = s;
        double v1 = bfb_sphere_box_volume(c, Rr, lo, hi1), v2 = bfb_sphere_box_volume(c, Rr, lo2, hi);
        CHECK_CLOSE(v1 + v2, v, 1e-12, 1e-14 * vsphere(Rr));
        /* translation invariance */
        double c2[3] = {c[0] + 3, c[1] - 2, c[2] + 7}, lo3[3], hi3[3];
        for (int q = 0; q < 3; ++q) {
            lo3[q] = lo[q] + c2[q] - c[q];
            hi3[q] = hi[q] + c2[q] - c[q];
        }
        CHECK_CLOSE(bfb_sphere_box_volume(c2, Rr, lo3, hi3), v, 1e-12, 1e-14);
    }
    /* Independent references: scipy nested adaptive quadrature of the
     * indicator (accurate to about 1e-9 there, hence the tolerance):
     * box [-0.2,0.5]x[0.1,0.9]x[-0.6,0.3], R = 1 centred at the origin ... */
    CHECK_REL(box_vol(0, 0, 0, 1, -0.2, 0.5, 0.1, 0.9, -0.6, 0.3), 0.49059826763990944, 1e-8);
    /* ... and box [0.3,1.2]x[-0.4,0.2]x[0.1,0.7]. */
    CHECK_REL(box_vol(0, 0, 0, 1, 0.3, 1.2, -0.4, 0.2, 0.1, 0.7), 0.2063345722887559, 1e-8);
    /* Scaling: V(lambda c, lambda R, lambda box) = lambda^3 V. */
    CHECK_REL(box_vol(0, 0, 0, 2.5e-4, -0.5e-4, 1.25e-4, 0.25e-4, 2.25e-4, -1.5e-4, 0.75e-4),
              0.49059826763990944 * pow(2.5e-4, 3), 1e-8);
}

static bfb_box_mesh mesh_1mm(int nx, int ny, int nz)
{
    bfb_box_mesh m = {{0, 0, 0}, {1e-3, 1e-3, 1e-3}, {nx, ny, nz}};
    return m;
}

static void test_box_fractions(void)
{
    bfb_box_mesh m = mesh_1mm(4, 4, 4);
    bfb_label cells[64];
    double fr[64];
    size_t n = 0;
    /* Fully inside cell (1,2,3): one cell, fraction exactly 1. */
    double x1[3] = {1.5e-3, 2.5e-3, 3.5e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, x1, 0.6e-3, 64, cells, fr, &n) == BFB_OK);
    CHECK(n == 1 && cells[0] == 1 + 4 * (2 + 4 * 3) && fr[0] == 1.0);
    /* Centred on the face x = 2 mm: 1/2, 1/2. */
    double x2[3] = {2e-3, 1.5e-3, 1.5e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, x2, 0.8e-3, 64, cells, fr, &n) == BFB_OK);
    CHECK(n == 2);
    for (size_t q = 0; q < n; ++q) CHECK_REL(fr[q], 0.5, 1e-14);
    /* Edge x = 2, y = 1 mm: four quarters. */
    double x3[3] = {2e-3, 1e-3, 1.5e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, x3, 0.8e-3, 64, cells, fr, &n) == BFB_OK);
    CHECK(n == 4);
    for (size_t q = 0; q < n; ++q) CHECK_REL(fr[q], 0.25, 1e-14);
    /* Corner (2,2,2) mm: eight eighths. */
    double x4[3] = {2e-3, 2e-3, 2e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, x4, 0.8e-3, 64, cells, fr, &n) == BFB_OK);
    CHECK(n == 8);
    for (size_t q = 0; q < n; ++q) CHECK_REL(fr[q], 0.125, 1e-14);
    /* Too small a buffer. */
    CHECK(bfb_sphere_box_mesh_fractions(&m, x4, 0.8e-3, 4, cells, fr, &n) == BFB_ERANGE);
    CHECK(n >= 8);
    /* Entirely outside the mesh. */
    double xo[3] = {-1e-3, 1e-3, 1e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, xo, 0.8e-3, 64, cells, fr, &n) == BFB_ENOTFOUND);
    /* Centred on the wall x = 0: the outer half is redistributed, so the two
     * in-mesh cells hold 1/2 each of the whole particle. */
    double xw[3] = {0.0, 1e-3, 1.5e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, xw, 0.8e-3, 64, cells, fr, &n) == BFB_OK);
    CHECK(n == 2);
    for (size_t q = 0; q < n; ++q) CHECK_REL(fr[q], 0.5, 1e-14);
    /* Poking through the wall x = 0 but otherwise inside cell 0: all of V_p there. */
    double xq[3] = {0.1e-3, 0.5e-3, 0.5e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, xq, 0.8e-3, 64, cells, fr, &n) == BFB_OK);
    CHECK(n == 1 && cells[0] == 0 && fr[0] == 1.0);
    /* A particle larger than a cell (d = 2.5 mm): fractions match the direct
     * volumes and sum to 1. */
    double xb[3] = {2.1e-3, 1.9e-3, 2.2e-3};
    CHECK(bfb_sphere_box_mesh_fractions(&m, xb, 2.5e-3, 64, cells, fr, &n) == BFB_OK);
    double s = 0;
    for (size_t q = 0; q < n; ++q) {
        double lo[3], hi[3];
        bfb_box_mesh_cell_bounds(&m, cells[q], lo, hi);
        CHECK_REL(fr[q], bfb_sphere_box_volume(xb, 1.25e-3, lo, hi) / vsphere(1.25e-3), 1e-12);
        s += fr[q];
    }
    CHECK_REL(s, 1.0, 1e-14);
}

/* Locator that counts calls, wrapping the box locator. */
static int n_locate_calls = 0;
static bfb_label counting_box_locator(const double x[3], bfb_label hint, void *user)
{
    ++n_locate_calls;
    return bfb_locate_fn_box(x, hint, user);
}

static void test_sampled_fractions(void)
{
    bfb_box_mesh m = mesh_1mm(4, 4, 4);
    bfb_label cells[32];
    double fr[32];
    size_t n = 0;
    double x1[3] = {1.5e-3, 2.5e-3, 3.5e-3};
    bfb_label c1 = bfb_box_mesh_locate(&m, x1);
    n_locate_calls = 0;
    CHECK(bfb_sphere_sample_fractions(x1, 0.6e-3, c1, counting_box_locator, &m, 32, cells, fr, &n) ==
          BFB_OK);
    CHECK(n_locate_calls == BFB_SPHERE_QUAD_NPOINTS);
    CHECK(n == 1 && cells[0] == c1 && fr[0] == 1.0);
    /* Face, edge, corner: exactly 1/2, 1/4, 1/8 because the rule is symmetric
     * and no sample point lies on a coordinate plane. */
    double xs[3][3] = {{2e-3, 1.5e-3, 1.5e-3}, {2e-3, 1e-3, 1.5e-3}, {2e-3, 2e-3, 2e-3}};
    size_t ns[3] = {2, 4, 8};
    for (int k = 0; k < 3; ++k) {
        bfb_label c = bfb_box_mesh_locate(&m, xs[k]);
        CHECK(bfb_sphere_sample_fractions(xs[k], 0.8e-3, c, bfb_locate_fn_box, &m, 32, cells, fr,
                                          &n) == BFB_OK);
        CHECK(n == ns[k]);
        for (size_t q = 0; q < n; ++q) CHECK(fr[q] == 1.0 / (double)ns[k]);
    }
    /* Wall: sample points outside are renormalised onto the inside ones. */
    double xw[3] = {0.0, 1.5e-3, 1.5e-3};
    CHECK(bfb_sphere_sample_fractions(xw, 0.8e-3, 0, bfb_locate_fn_box, &m, 32, cells, fr, &n) ==
          BFB_OK);
    CHECK(n == 1 && fr[0] == 1.0);
    CHECK(bfb_sphere_sample_fractions(xw, 0.8e-3, 0, bfb_locate_fn_box, &m, 0, cells, fr, &n) ==
          BFB_ERANGE);
    double xo[3] = {-5e-3, 0, 0};
    CHECK(bfb_sphere_sample_fractions(xo, 0.8e-3, 0, bfb_locate_fn_box, &m, 32, cells, fr, &n) ==
          BFB_ENOTFOUND);
    /* Against the exact split for random positions (d = 0.8 h): a 32-point
     * rule has a granularity of 1/32; measured worst cell error 0.18, mean
     * error per overlapped cell 0.05.  This is why the exact box
     * model exists for structured meshes. */
    double worst = 0.0, sum_err = 0.0;
    size_t n_err = 0;
    for (int t = 0; t < 200; ++t) {
        double x[3] = {1e-3 + 2e-3 * urand(), 1e-3 + 2e-3 * urand(), 1e-3 + 2e-3 * urand()};
        double d = 0.8e-3;
        bfb_label ce[64];
        double fe[64];
        size_t ne = 0;
        CHECK(bfb_sphere_box_mesh_fractions(&m, x, d, 64, ce, fe, &ne) == BFB_OK);
        CHECK(bfb_sphere_sample_fractions(x, d, bfb_box_mesh_locate(&m, x), bfb_locate_fn_box, &m,
                                          32, cells, fr, &n) == BFB_OK);
        double s = 0;
        for (size_t q = 0; q < n; ++q) {
            s += fr[q];
            double exact = 0.0;
            for (size_t j = 0; j < ne; ++j)
                if (ce[j] == cells[q]) exact = fe[j];
            if (fabs(fr[q] - exact) > worst) worst = fabs(fr[q] - exact);
            sum_err += fabs(fr[q] - exact);
            ++n_err;
        }
        CHECK_REL(s, 1.0, 1e-15);
    }
    CHECK(worst < 0.25);
    CHECK(sum_err / (double)n_err < 0.06);
    printf("sampled vs exact split over 200 particles: worst cell-fraction error %.4f, mean %.4f\n",
           worst, sum_err / (double)n_err);
}

static void test_voidage_centre(void)
{
    /* 2 x 2 x 1 cells of 1 mm^3, particles of d = 0.5 mm:
     * V_p = pi/6 * 1.25e-10 = 6.5449847e-11 m3.
     * Three in cell 0 -> eps = 1 - 3*6.5449847e-11/1e-9 = 0.80365046,
     * one in cell 3  -> eps = 1 - 0.065449847 = 0.93455015, cells 1, 2 empty -> 1,
     * one lost (cell -1). */
    const double Vp = PI / 6 * 1.25e-10, Vc[4] = {1e-9, 1e-9, 1e-9, 1e-9};
    bfb_label cell[5] = {0, 3, 0, -1, 0};
    double d[5] = {5e-4, 5e-4, 5e-4, 5e-4, 5e-4}, eps[4], Vs[4];
    bfb_voidage_stats st;
    CHECK(bfb_voidage_centre(5, cell, d, 4, Vc, 0.1, 1.0, eps, Vs, &st) == BFB_OK);
    CHECK_REL(eps[0], 1 - 3 * Vp / 1e-9, 1e-15);
    CHECK_REL(eps[0], 0.8036504591506380, 1e-14);
    CHECK(eps[1] == 1.0 && eps[2] == 1.0);
    CHECK_REL(eps[3], 1 - Vp / 1e-9, 1e-15);
    CHECK_REL(Vs[0], 3 * Vp, 1e-15);
    CHECK(st.n_particles_lost == 1 && st.n_clipped == 0);
    CHECK_REL(st.V_solid_m3, 4 * Vp, 1e-15);
    /* Clipping: eps_min = 0.85 clips cell 0, eps_max = 0.99 clips the two empty cells. */
    CHECK(bfb_voidage_centre(5, cell, d, 4, Vc, 0.85, 0.99, eps, NULL, &st) == BFB_OK);
    CHECK(eps[0] == 0.85 && eps[1] == 0.99 && eps[2] == 0.99);
    CHECK_REL(eps[3], 1 - Vp / 1e-9, 1e-15);
    CHECK(st.n_clipped_min == 1 && st.n_clipped_max == 2 && st.n_clipped == 3);
    /* Overfull cell (eps < 0 before clipping) is clipped, not negative. */
    bfb_label many[20];
    double dd[20];
    for (int i = 0; i < 20; ++i) {
        many[i] = 1;
        dd[i] = 1e-3;
    }
    CHECK(bfb_voidage_centre(20, many, dd, 4, Vc, 0.3, 1.0, eps, Vs, &st) == BFB_OK);
    CHECK(eps[1] == 0.3 && st.n_clipped_min == 1);
    CHECK(Vs[1] > 1e-9); /* the unclipped solid volume is reported */
    /* Bad arguments. */
    CHECK(bfb_voidage_centre(5, cell, d, 4, Vc, 0.0, 1.0, eps, NULL, NULL) == BFB_EINVAL);
    CHECK(bfb_voidage_centre(5, cell, d, 4, Vc, 0.5, 0.4, eps, NULL, NULL) == BFB_EINVAL);
    CHECK(bfb_voidage_centre(5, cell, d, 4, Vc, 0.5, 1.1, eps, NULL, NULL) == BFB_EINVAL);
    d[2] = -1;
    CHECK(bfb_voidage_centre(5, cell, d, 4, Vc, 0.1, 1.0, eps, NULL, NULL) == BFB_EINVAL);
}

static void test_voidage_divided(void)
{
    /* 2 x 2 x 2 cells of 1 mm; one particle d = 0.8 mm on the central node
     * (1,1,1) mm: each cell gets V_p/8, V_p = pi/6*5.12e-10 = 2.6808257e-10 m3,
     * eps = 1 - 2.6808257e-10/8/1e-9 = 0.96648968 in all eight cells --
     * for both divided models; the centre model puts it all in cell 7
     * (the upper cell owns points on faces). */
    bfb_box_mesh m = mesh_1mm(2, 2, 2);
    const double Vp = PI / 6 * 0.512e-9;
    double x[3] = {1e-3, 1e-3, 1e-3}, d[1] = {0.8e-3};
    double eps[8], Vs[8], Vc[8];
    for (int c = 0; c < 8; ++c) Vc[c] = 1e-9;
    bfb_voidage_stats st;
    CHECK(bfb_voidage_divided_box(&m, 1, x, d, 0.1, 1.0, eps, Vs, &st) == BFB_OK);
    for (int c = 0; c < 8; ++c) CHECK_REL(eps[c], 1 - Vp / 8 / 1e-9, 1e-14);
    CHECK_REL(eps[0], 0.96648967836170885, 1e-14);
    CHECK_REL(st.V_solid_m3, Vp, 1e-15);
    bfb_label cell[1] = {bfb_box_mesh_locate(&m, x)};
    CHECK(cell[0] == 7);
    CHECK(bfb_voidage_divided_sampled(1, x, d, cell, bfb_locate_fn_box, &m, 8, Vc, 0.1, 1.0, eps, Vs,
                                      &st) == BFB_OK);
    for (int c = 0; c < 8; ++c) CHECK_REL(eps[c], 1 - Vp / 8 / 1e-9, 1e-14);
    CHECK(bfb_voidage_centre(1, cell, d, 8, Vc, 0.1, 1.0, eps, Vs, &st) == BFB_OK);
    CHECK_REL(eps[7], 1 - Vp / 1e-9, 1e-15);
    CHECK(eps[0] == 1.0);

    /* Face-centred (x = 1 mm, cell centre in y, z): cells 0 and 1 get half each. */
    double xf[3] = {1e-3, 0.5e-3, 0.5e-3};
    CHECK(bfb_voidage_divided_box(&m, 1, xf, d, 0.1, 1.0, eps, Vs, &st) == BFB_OK);
    CHECK_REL(Vs[0], Vp / 2, 1e-14);
    CHECK_REL(Vs[1], Vp / 2, 1e-14);
    for (int c = 2; c < 8; ++c) CHECK(Vs[c] == 0.0 && eps[c] == 1.0);
    /* Edge-centred along z (x = y = 1 mm, z = 0.5 mm): cells 0..3 get a quarter. */
    double xe[3] = {1e-3, 1e-3, 0.5e-3};
    CHECK(bfb_voidage_divided_box(&m, 1, xe, d, 0.1, 1.0, eps, Vs, &st) == BFB_OK);
    for (int c = 0; c < 4; ++c) CHECK_REL(Vs[c], Vp / 4, 1e-14);
    for (int c = 4; c < 8; ++c) CHECK(Vs[c] == 0.0);

    /* Random bed in a 6 x 8 x 3 mesh of 0.5 mm cells (paper resolution),
     * d = 0.3..0.6 mm, some touching the walls: total solid volume conserved. */
    bfb_box_mesh mp = {{0, 0, 0}, {0.5e-3, 0.5e-3, 0.5e-3}, {6, 8, 3}};
    enum { NP = 300 };
    double *xp = malloc(3 * NP * sizeof *xp), *dp = malloc(NP * sizeof *dp);
    bfb_label *cp = malloc(NP * sizeof *cp);
    double Vtot = 0;
    for (int i = 0; i < NP; ++i) {
        dp[i] = 0.3e-3 + 0.3e-3 * urand();
        xp[3 * i] = 3e-3 * urand();
        xp[3 * i + 1] = 4e-3 * urand();
        xp[3 * i + 2] = 1.5e-3 * urand();
        cp[i] = bfb_box_mesh_locate(&mp, xp + 3 * i);
        Vtot += PI / 6 * dp[i] * dp[i] * dp[i];
    }
    double e2[144], V2[144], Vc2[144];
    for (int c = 0; c < 144; ++c) Vc2[c] = 0.125e-9;
    double sum;
    CHECK(bfb_voidage_divided_box(&mp, NP, xp, dp, 1e-3, 1.0, e2, V2, &st) == BFB_OK);
    sum = 0;
    for (int c = 0; c < 144; ++c) sum += V2[c];
    CHECK_REL(sum, Vtot, 1e-13);
    CHECK_REL(st.V_solid_m3, Vtot, 1e-13);
    CHECK(st.n_particles_lost == 0);
    CHECK(bfb_voidage_divided_sampled(NP, xp, dp, cp, bfb_locate_fn_box, &mp, 144, Vc2, 1e-3, 1.0,
                                      e2, V2, &st) == BFB_OK);
    sum = 0;
    for (int c = 0; c < 144; ++c) sum += V2[c];
    CHECK_REL(sum, Vtot, 1e-13);
    CHECK(bfb_voidage_centre(NP, cp, dp, 144, Vc2, 1e-3, 1.0, e2, V2, &st) == BFB_OK);
    sum = 0;
    for (int c = 0; c < 144; ++c) sum += V2[c];
    CHECK_REL(sum, Vtot, 1e-13);
    /* The sampled model works through the face-based walk locator as well
     * and gives the same result as the box locator. */
    bfb_poly_mesh_owned pm;
    CHECK(bfb_poly_mesh_from_box(&mp, &pm) == BFB_OK);
    bfb_poly_locator L = {&pm.mesh, 1e-15};
    double e3[144], V3[144];
    CHECK(bfb_voidage_divided_sampled(NP, xp, dp, cp, bfb_locate_fn_box, &mp, 144, Vc2, 1e-3, 1.0,
                                      e2, V2, &st) == BFB_OK);
    CHECK(bfb_voidage_divided_sampled(NP, xp, dp, cp, bfb_locate_fn_poly, &L, 144, Vc2, 1e-3, 1.0,
                                      e3, V3, &st) == BFB_OK);
    for (int c = 0; c < 144; ++c) CHECK_CLOSE(V3[c], V2[c], 1e-13, 1e-25);
    bfb_poly_mesh_owned_free(&pm);
    /* A lost particle (centre cell -1) is counted and not deposited. */
    cp[0] = -1;
    CHECK(bfb_voidage_divided_sampled(NP, xp, dp, cp, bfb_locate_fn_box, &mp, 144, Vc2, 1e-3, 1.0,
                                      e2, V2, &st) == BFB_OK);
    CHECK(st.n_particles_lost == 1);
    CHECK_REL(st.V_solid_m3, Vtot - PI / 6 * dp[0] * dp[0] * dp[0], 1e-13);
    /* A particle wholly outside the box mesh is lost for the exact model. */
    xp[0] = -1.0;
    CHECK(bfb_voidage_divided_box(&mp, NP, xp, dp, 1e-3, 1.0, e2, V2, &st) == BFB_OK);
    CHECK(st.n_particles_lost == 1);
    free(xp);
    free(dp);
    free(cp);
    /* Clipping in the divided models. */
    double xc[3] = {0.5e-3, 0.5e-3, 0.5e-3}, dc[1] = {0.9e-3};
    CHECK(bfb_voidage_divided_box(&m, 1, xc, dc, 0.9999, 1.0, eps, Vs, &st) == BFB_OK);
    CHECK(st.n_clipped_min == 1 && eps[0] == 0.9999 && st.n_clipped == 1);
    bfb_label c0[1] = {0};
    CHECK(bfb_voidage_divided_sampled(1, xc, dc, c0, bfb_locate_fn_box, &m, 8, Vc, 0.2, 0.99, eps,
                                      Vs, &st) == BFB_OK);
    CHECK(st.n_clipped_max == 7 && st.n_clipped_min == 0);
}

/* The weights path: the same voidage as the centre and the sampled models bit for bit,
 * and a cell packed beyond eps_min: eps at the bound, the solid volume beyond it reported,
 * and the scale that makes the particles' exchange that of the clipped solid fraction. */
static void test_voidage_weighted(void)
{
    bfb_box_mesh m = mesh_1mm(2, 2, 2);
    double Vc[8];
    for (int c = 0; c < 8; ++c) Vc[c] = 1e-9;
    enum { NPW = 3 };
    double x[3 * NPW] = {1e-3, 1e-3, 1e-3, 0.3e-3, 0.4e-3, 0.6e-3, 1.7e-3, 0.2e-3, 1.5e-3};
    double d[NPW] = {0.8e-3, 0.5e-3, 0.6e-3};
    bfb_label cell[NPW];
    for (int i = 0; i < NPW; ++i) cell[i] = bfb_box_mesh_locate(&m, x + 3 * i);
    size_t offs[NPW + 1];
    bfb_label cells[BFB_SPHERE_QUAD_NPOINTS * NPW];
    double w[BFB_SPHERE_QUAD_NPOINTS * NPW], eps[8], eps_ref[8], Vs[8], Vs_ref[8], scale[8];
    bfb_voidage_stats st, st_ref;
    size_t lost = 9;
    CHECK(bfb_particle_weights_sampled(NPW, x, d, cell, bfb_locate_fn_box, &m, 8, offs, cells, w,
                                       &lost) == BFB_OK);
    CHECK(lost == 0 && offs[1] == 8); /* the first sits on the central node: 8 cells */
    for (int i = 0; i < NPW; ++i) {
        double sum = 0;
        for (size_t q = offs[i]; q < offs[i + 1]; ++q) sum += w[q];
        CHECK_REL(sum, 1.0, 1e-15);
    }
    CHECK(bfb_voidage_weighted(NPW, offs, cells, w, d, 8, Vc, 0.1, 1.0, eps, Vs, scale, &st) == BFB_OK);
    CHECK(bfb_voidage_divided_sampled(NPW, x, d, cell, bfb_locate_fn_box, &m, 8, Vc, 0.1, 1.0, eps_ref,
                                      Vs_ref, &st_ref) == BFB_OK);
    for (int c = 0; c < 8; ++c) CHECK(eps[c] == eps_ref[c] && Vs[c] == Vs_ref[c] && scale[c] == 1.0);
    CHECK(st.V_solid_m3 == st_ref.V_solid_m3 && st.n_clipped == 0 && st.V_clipped_m3 == 0.0);
    CHECK(bfb_particle_weights_centre(NPW, cell, 8, offs, cells, w) == BFB_OK);
    CHECK(bfb_voidage_weighted(NPW, offs, cells, w, d, 8, Vc, 0.1, 1.0, eps, Vs, NULL, &st) == BFB_OK);
    CHECK(bfb_voidage_centre(NPW, cell, d, 8, Vc, 0.1, 1.0, eps_ref, Vs_ref, &st_ref) == BFB_OK);
    for (int c = 0; c < 8; ++c) CHECK(eps[c] == eps_ref[c] && Vs[c] == Vs_ref[c]);

    /* Cell 0 packed beyond the bound: 12 spheres of 0.5 mm (solid fraction 0.785) */
    enum { NPK = 12 };
    bfb_label pc[NPK];
    double pd[NPK];
    for (int i = 0; i < NPK; ++i) {
        pc[i] = 0;
        pd[i] = 0.5e-3;
    }
    const double Vraw = NPK * PI / 6 * 1.25e-10;
    size_t po[NPK + 1];
    bfb_label pcells[NPK];
    double pw[NPK];
    CHECK(bfb_particle_weights_centre(NPK, pc, 8, po, pcells, pw) == BFB_OK);
    CHECK(bfb_voidage_weighted(NPK, po, pcells, pw, pd, 8, Vc, 0.3, 1.0, eps, Vs, scale, &st) == BFB_OK);
    CHECK(eps[0] == 0.3 && st.n_clipped_min == 1);
    CHECK_REL(Vs[0], Vraw, 1e-15);                         /* the particles' own volume */
    CHECK_REL(st.V_clipped_m3, Vraw - 0.7e-9, 1e-14);      /* what the gas does not see */
    CHECK_REL(scale[0] * Vs[0], (1 - eps[0]) * Vc[0], 1e-15); /* exchange as the clipped cell */
    CHECK(scale[1] == 1.0);
    CHECK(bfb_voidage_weighted(NPK, po, pcells, pw, pd, 8, Vc, 0.5, 0.4, eps, Vs, scale, &st) == BFB_EINVAL);
}

int main(void)
{
    test_voidage_weighted();
    test_quadrature();
    test_sphere_box();
    test_box_fractions();
    test_sampled_fractions();
    test_voidage_centre();
    test_voidage_divided();
    return bfb_test_report("coupling_voidage");
}
