/* bfbVoidage.c -- centre and divided voidage, sphere-box intersection volume. */
#include "bfbVoidage.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double BFB_PI = 3.14159265358979323846;

/* ---- 32-point degree-5 ball quadrature (see bfbVoidage.h) ---- */

#define QS 0.220939382628604964
#define QA 0.301714183441842541
#define QB 0.754402341077846383

static const double quad_pts[BFB_SPHERE_QUAD_NPOINTS][3] = {
    /* (+-s,+-s,+-s) */
    {QS, QS, QS}, {-QS, QS, QS}, {QS, -QS, QS}, {-QS, -QS, QS},
    {QS, QS, -QS}, {-QS, QS, -QS}, {QS, -QS, -QS}, {-QS, -QS, -QS},
    /* b on the z axis: (+-a,+-a,+-b) */
    {QA, QA, QB}, {-QA, QA, QB}, {QA, -QA, QB}, {-QA, -QA, QB},
    {QA, QA, -QB}, {-QA, QA, -QB}, {QA, -QA, -QB}, {-QA, -QA, -QB},
    /* b on the y axis: (+-a,+-b,+-a) */
    {QA, QB, QA}, {-QA, QB, QA}, {QA, -QB, QA}, {-QA, -QB, QA},
    {QA, QB, -QA}, {-QA, QB, -QA}, {QA, -QB, -QA}, {-QA, -QB, -QA},
    /* b on the x axis: (+-b,+-a,+-a) */
    {QB, QA, QA}, {-QB, QA, QA}, {QB, -QA, QA}, {-QB, -QA, QA},
    {QB, QA, -QA}, {-QB, QA, -QA}, {QB, -QA, -QA}, {-QB, -QA, -QA},
};

static const double quad_w[BFB_SPHERE_QUAD_NPOINTS] = {
    0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125,
    0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125,
    0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125,
    0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125, 0.03125};

const double (*bfb_sphere_quadrature_points(void))[3] { return quad_pts; }
const double *bfb_sphere_quadrature_weights(void) { return quad_w; }

/* ---- sphere surface area in orthant-like regions --------------------------
 * Archimedes: on a sphere of radius R the area element is R dphi dz, so the
 * area in {x>a, y>b, z>c} (a, b >= 0) is R times the integral over z of the
 * angle of the circle of radius rho(z) = sqrt(R^2 - z^2) that lies in the
 * quadrant {x>a, y>b}:  acos(a/rho) - asin(b/rho) = acos(a/rho) + acos(b/rho) - pi/2.
 * An antiderivative of acos(a/rho(z)) (a >= 0, |z| <= q = sqrt(R^2 - a^2)),
 * by parts and the standard integral of 1/((R^2-z^2) sqrt(q^2-z^2)):
 *   G_a(z) = z acos(a/rho) - a asin(z/q) + R atan(a z / (R s)),  s = sqrt(q^2 - z^2).
 * acos and asin near +-1 lose half the digits (acos(1 - 1e-16) = 1.5e-8), so
 * every angle is written as an atan2 of the two legs, a/rho -> (a, s) and
 * z/q -> (z, s), and s is passed in: at the ends of the z range it is known
 * exactly (at z = +-Z, Z^2 = R^2 - a^2 - b^2, the legs are s_a = b, s_b = a),
 * which recomputing sqrt(q^2 - Z^2) would spoil. */
static double G_acos(double a, double z, double s, double R)
{
    /* acos(a/rho): at the pole (a = s = 0) the limit is pi/2 */
    double ang = (a == 0.0 && s == 0.0) ? 0.5 * 3.14159265358979323846 : atan2(s, a);
    return z * ang - a * atan2(z, s) + R * atan2(a * z, R * s);
}

static double leg(double R, double a, double z)
{
    double v = R * R - a * a - z * z;
    return v > 0.0 ? sqrt(v) : 0.0;
}

/* Area of the sphere in {x>a, y>b, z>c}, a, b >= 0, any c (c = -inf allowed). */
static double area_oct(double a, double b, double c, double R)
{
    double Z2 = R * R - a * a - b * b;
    if (Z2 <= 0.0) return 0.0;
    double Z = sqrt(Z2);
    if (c >= Z) return 0.0;
    double Fz = G_acos(a, Z, b, R) + G_acos(b, Z, a, R) - 0.5 * BFB_PI * Z;
    double Fl;
    if (c > -Z)
        Fl = G_acos(a, c, leg(R, a, c), R) + G_acos(b, c, leg(R, b, c), R) - 0.5 * BFB_PI * c;
    else
        Fl = G_acos(a, -Z, b, R) + G_acos(b, -Z, a, R) + 0.5 * BFB_PI * Z;
    double A = R * (Fz - Fl);
    return A > 0.0 ? A : 0.0;
}

/* Area of the zone {x>a}: 2 pi R (R - a), clamped to the sphere. */
static double area_cap(double a, double R)
{
    if (a >= R) return 0.0;
    if (a <= -R) return 4.0 * BFB_PI * R * R;
    return 2.0 * BFB_PI * R * (R - a);
}

/* {x>a, y>b}: reflect negative bounds using {x>a} = all - {x<=a} and the
 * symmetry {x<a} ~ {x>-a}. */
static double area_gt2(double a, double b, double R)
{
    if (a < 0.0) return area_cap(b, R) - area_gt2(-a, b, R);
    if (b < 0.0) return area_cap(a, R) - area_gt2(a, -b, R);
    return area_oct(a, b, -INFINITY, R);
}

static double area_gt3(double a, double b, double c, double R)
{
    if (a < 0.0) return area_gt2(b, c, R) - area_gt3(-a, b, c, R);
    if (b < 0.0) return area_gt2(a, c, R) - area_gt3(a, -b, c, R);
    return area_oct(a, b, c, R);
}

/* ---- disk area in rectangles ---- */

/* Disk of radius r, area in {y>b}. */
static double disk_seg(double b, double r)
{
    if (b >= r) return 0.0;
    if (b <= -r) return BFB_PI * r * r;
    double X = sqrt(r * r - b * b);
    return r * r * atan2(X, b) - b * X; /* acos(b/r) as atan2: accurate near tangency */
}

/* Disk of radius r, area in {y>a, z>b}. */
static double disk_quad(double a, double b, double r)
{
    if (a < 0.0) return disk_seg(b, r) - disk_quad(-a, b, r);
    if (b < 0.0) return disk_seg(a, r) - disk_quad(a, -b, r);
    if (a * a + b * b >= r * r) return 0.0;
    double X = sqrt(r * r - b * b), Y = sqrt(r * r - a * a);
    /* acos(b/r) - asin(a/r), as atan2 for accuracy near tangency */
    double A = 0.5 * r * r * (atan2(X, b) - atan2(a, Y)) - 0.5 * (b * X + a * Y) + a * b;
    return A > 0.0 ? A : 0.0;
}

double bfb_sphere_box_volume(const double c[3], double R, const double lo[3],
                             const double hi[3])
{
    if (!(R > 0.0)) return 0.0;
    double l[3], h[3];
    for (int k = 0; k < 3; ++k) {
        /* Relative to the centre; bounds beyond the sphere change nothing but
         * are clamped to keep the arithmetic well scaled. */
        l[k] = lo[k] - c[k];
        h[k] = hi[k] - c[k];
        if (l[k] < -R) l[k] = -R;
        if (h[k] > R) h[k] = R;
        if (!(h[k] > l[k])) return 0.0;
    }
    /* Sphere area inside the box: inclusion-exclusion over the 8 corners of
     * the "greater than" area function. */
    double As = 0.0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k) {
                double s = ((i + j + k) & 1) ? -1.0 : 1.0;
                As += s * area_gt3(i ? h[0] : l[0], j ? h[1] : l[1], k ? h[2] : l[2], R);
            }
    double V = R * As;
    /* Planar faces: d_f A_f with d_f = x.n on the face (n outward). */
    for (int a = 0; a < 3; ++a) {
        int p = (a + 1) % 3, q = (a + 2) % 3;
        for (int side = 0; side < 2; ++side) {
            double d = side ? h[a] : l[a];
            if (fabs(d) >= R) continue;
            double r = sqrt(R * R - d * d);
            double Af = disk_quad(l[p], l[q], r) - disk_quad(h[p], l[q], r) -
                        disk_quad(l[p], h[q], r) + disk_quad(h[p], h[q], r);
            V += (side ? d : -d) * Af;
        }
    }
    V /= 3.0;
    double Vs = 4.0 / 3.0 * BFB_PI * R * R * R;
    if (V < 0.0) V = 0.0;
    if (V > Vs) V = Vs;
    return V;
}

/* ---- per-particle fractions ---- */

int bfb_sphere_sample_fractions(const double xc[3], double d_p, bfb_label centre_cell,
                                bfb_locate_fn locate, void *user, size_t cap,
                                bfb_label *cells, double *frac, size_t *n_out)
{
    if (!xc || !locate || !n_out || !(d_p > 0.0) || !isfinite(d_p)) return BFB_EINVAL;
    bfb_label lc[BFB_SPHERE_QUAD_NPOINTS];
    double lw[BFB_SPHERE_QUAD_NPOINTS];
    size_t n = 0;
    double w_in = 0.0;
    const double R = 0.5 * d_p;
    for (int k = 0; k < BFB_SPHERE_QUAD_NPOINTS; ++k) {
        double p[3] = {xc[0] + R * quad_pts[k][0], xc[1] + R * quad_pts[k][1],
                       xc[2] + R * quad_pts[k][2]};
        bfb_label c = locate(p, centre_cell, user);
        if (c < 0) continue;
        w_in += quad_w[k];
        size_t m = 0;
        while (m < n && lc[m] != c) ++m;
        if (m == n) {
            lc[n] = c;
            lw[n] = 0.0;
            ++n;
        }
        lw[m] += quad_w[k];
    }
    *n_out = n;
    if (n == 0) return BFB_ENOTFOUND;
    if (n > cap || !cells || !frac) return BFB_ERANGE;
    for (size_t m = 0; m < n; ++m) {
        cells[m] = lc[m];
        frac[m] = lw[m] / w_in;
    }
    return BFB_OK;
}

/* Index range of cells along axis a overlapped by [x-R, x+R]; 0 if none. */
static int axis_range(const bfb_box_mesh *m, int a, double x, double R, bfb_label *i0,
                      bfb_label *i1)
{
    double lo = (x - R - m->origin[a]) / m->spacing[a];
    double hi = (x + R - m->origin[a]) / m->spacing[a];
    if (!(hi > 0.0) || !(lo < (double)m->n[a])) return 0;
    double f0 = floor(lo), f1 = floor(hi);
    *i0 = f0 < 0.0 ? 0 : (bfb_label)f0;
    *i1 = f1 >= (double)m->n[a] ? m->n[a] - 1 : (bfb_label)f1;
    return *i0 <= *i1;
}

int bfb_sphere_box_mesh_fractions(const bfb_box_mesh *m, const double xc[3], double d_p,
                                  size_t cap, bfb_label *cells, double *frac, size_t *n_out)
{
    if (!m || !xc || !n_out || !(d_p > 0.0) || !isfinite(d_p) || !isfinite(xc[0]) ||
        !isfinite(xc[1]) || !isfinite(xc[2]))
        return BFB_EINVAL;
    const double R = 0.5 * d_p;
    bfb_label r0[3], r1[3];
    *n_out = 0;
    for (int a = 0; a < 3; ++a)
        if (!axis_range(m, a, xc[a], R, &r0[a], &r1[a])) return BFB_ENOTFOUND;
    size_t need = (size_t)(r1[0] - r0[0] + 1) * (size_t)(r1[1] - r0[1] + 1) *
                  (size_t)(r1[2] - r0[2] + 1);
    if (need > cap || !cells || !frac) {
        *n_out = need;
        return BFB_ERANGE;
    }
    if (need == 1) { /* wholly inside one cell (up to the walls): the common case */
        cells[0] = bfb_box_mesh_cell_index(m, r0[0], r0[1], r0[2]);
        frac[0] = 1.0;
        *n_out = 1;
        return BFB_OK;
    }
    size_t n = 0;
    double total = 0.0;
    for (bfb_label k = r0[2]; k <= r1[2]; ++k)
        for (bfb_label j = r0[1]; j <= r1[1]; ++j)
            for (bfb_label i = r0[0]; i <= r1[0]; ++i) {
                bfb_label c = bfb_box_mesh_cell_index(m, i, j, k);
                double lo[3], hi[3];
                bfb_box_mesh_cell_bounds(m, c, lo, hi);
                double v = bfb_sphere_box_volume(xc, R, lo, hi);
                if (v > 0.0) {
                    cells[n] = c;
                    frac[n] = v;
                    total += v;
                    ++n;
                }
            }
    *n_out = n;
    if (n == 0 || !(total > 0.0)) {
        *n_out = 0;
        return BFB_ENOTFOUND;
    }
    for (size_t q = 0; q < n; ++q) frac[q] /= total;
    return BFB_OK;
}

/* ---- voidage ---- */

static int check_bounds(double eps_min, double eps_max)
{
    return isfinite(eps_min) && isfinite(eps_max) && eps_min > 0.0 && eps_min <= eps_max &&
           eps_max <= 1.0;
}

/* eps_g = 1 - Vs/Vc, clipped; Vs is in eps_g on entry. */
static void finish(size_t n_cells, const double *V_c, double eps_min, double eps_max,
                   double *eps_g, double *V_solid, bfb_voidage_stats *st)
{
    for (size_t c = 0; c < n_cells; ++c) {
        double vs = eps_g[c];
        if (V_solid) V_solid[c] = vs;
        double e = 1.0 - vs / V_c[c];
        if (e < eps_min) {
            st->V_clipped_m3 += vs - (1.0 - eps_min) * V_c[c];
            e = eps_min;
            st->n_clipped_min++;
        } else if (e > eps_max) {
            e = eps_max;
            st->n_clipped_max++;
        }
        eps_g[c] = e;
    }
    st->n_clipped = st->n_clipped_min + st->n_clipped_max;
}

static int check_cells(size_t n_cells, const double *V_c)
{
    for (size_t c = 0; c < n_cells; ++c)
        if (!(V_c[c] > 0.0) || !isfinite(V_c[c])) return 0;
    return 1;
}

int bfb_voidage_centre(size_t n_p, const bfb_label *cell, const double *d_p, size_t n_cells,
                       const double *V_c, double eps_min, double eps_max, double *eps_g,
                       double *V_solid, bfb_voidage_stats *stats)
{
    if ((n_p > 0 && (!cell || !d_p)) || (n_cells > 0 && (!V_c || !eps_g)) ||
        !check_bounds(eps_min, eps_max) || !check_cells(n_cells, V_c))
        return BFB_EINVAL;
    for (size_t i = 0; i < n_p; ++i)
        if (!(d_p[i] > 0.0) || !isfinite(d_p[i])) return BFB_EINVAL;
    bfb_voidage_stats st;
    memset(&st, 0, sizeof st);
    for (size_t c = 0; c < n_cells; ++c) eps_g[c] = 0.0;
    for (size_t i = 0; i < n_p; ++i) {
        bfb_label c = cell[i];
        if (c < 0 || (size_t)c >= n_cells) {
            st.n_particles_lost++;
            continue;
        }
        double vp = BFB_PI / 6.0 * d_p[i] * d_p[i] * d_p[i];
        eps_g[c] += vp;
        st.V_solid_m3 += vp;
    }
    finish(n_cells, V_c, eps_min, eps_max, eps_g, V_solid, &st);
    if (stats) *stats = st;
    return BFB_OK;
}

int bfb_voidage_divided_sampled(size_t n_p, const double *x, const double *d_p,
                                const bfb_label *cell, bfb_locate_fn locate, void *user,
                                size_t n_cells, const double *V_c, double eps_min,
                                double eps_max, double *eps_g, double *V_solid,
                                bfb_voidage_stats *stats)
{
    if ((n_p > 0 && (!cell || !d_p || !x)) || !locate || (n_cells > 0 && (!V_c || !eps_g)) ||
        !check_bounds(eps_min, eps_max) || !check_cells(n_cells, V_c))
        return BFB_EINVAL;
    for (size_t i = 0; i < n_p; ++i)
        if (!(d_p[i] > 0.0) || !isfinite(d_p[i])) return BFB_EINVAL;
    bfb_voidage_stats st;
    memset(&st, 0, sizeof st);
    for (size_t c = 0; c < n_cells; ++c) eps_g[c] = 0.0;
    bfb_label cl[BFB_SPHERE_QUAD_NPOINTS];
    double fr[BFB_SPHERE_QUAD_NPOINTS];
    for (size_t i = 0; i < n_p; ++i) {
        size_t n = 0;
        if (cell[i] < 0 || (size_t)cell[i] >= n_cells ||
            bfb_sphere_sample_fractions(x + 3 * i, d_p[i], cell[i], locate, user,
                                        BFB_SPHERE_QUAD_NPOINTS, cl, fr, &n) != BFB_OK) {
            st.n_particles_lost++;
            continue;
        }
        double vp = BFB_PI / 6.0 * d_p[i] * d_p[i] * d_p[i];
        int ok = 1;
        for (size_t q = 0; q < n; ++q)
            if (cl[q] < 0 || (size_t)cl[q] >= n_cells) ok = 0;
        if (!ok) { /* the locator returned an index outside the local cells */
            st.n_particles_lost++;
            continue;
        }
        for (size_t q = 0; q < n; ++q) eps_g[cl[q]] += fr[q] * vp;
        st.V_solid_m3 += vp;
    }
    finish(n_cells, V_c, eps_min, eps_max, eps_g, V_solid, &st);
    if (stats) *stats = st;
    return BFB_OK;
}

int bfb_voidage_divided_box(const bfb_box_mesh *m, size_t n_p, const double *x,
                            const double *d_p, double eps_min, double eps_max, double *eps_g,
                            double *V_solid, bfb_voidage_stats *stats)
{
    if (bfb_box_mesh_check(m) != BFB_OK || (n_p > 0 && (!x || !d_p)) || !eps_g ||
        !check_bounds(eps_min, eps_max))
        return BFB_EINVAL;
    double dmax = 0.0;
    for (size_t i = 0; i < n_p; ++i) {
        if (!(d_p[i] > 0.0) || !isfinite(d_p[i])) return BFB_EINVAL;
        if (d_p[i] > dmax) dmax = d_p[i];
    }
    /* Largest number of cells one particle can overlap. */
    size_t cap = 1;
    for (int a = 0; a < 3; ++a) {
        double per = floor(dmax / m->spacing[a]) + 2.0;
        if (per > (double)m->n[a]) per = (double)m->n[a];
        cap *= (size_t)per;
    }
    bfb_label *cl = malloc(cap * sizeof *cl);
    double *fr = malloc(cap * sizeof *fr);
    if (!cl || !fr) {
        free(cl);
        free(fr);
        return BFB_EINVAL;
    }
    const size_t n_cells = (size_t)bfb_box_mesh_n_cells(m);
    const double vc = m->spacing[0] * m->spacing[1] * m->spacing[2];
    bfb_voidage_stats st;
    memset(&st, 0, sizeof st);
    for (size_t c = 0; c < n_cells; ++c) eps_g[c] = 0.0;
    for (size_t i = 0; i < n_p; ++i) {
        size_t n = 0;
        if (bfb_sphere_box_mesh_fractions(m, x + 3 * i, d_p[i], cap, cl, fr, &n) != BFB_OK) {
            st.n_particles_lost++;
            continue;
        }
        double vp = BFB_PI / 6.0 * d_p[i] * d_p[i] * d_p[i];
        for (size_t q = 0; q < n; ++q) eps_g[cl[q]] += fr[q] * vp;
        st.V_solid_m3 += vp;
    }
    free(cl);
    free(fr);
    /* finish() wants a V_c array; the mesh is uniform, so use a scalar loop. */
    for (size_t c = 0; c < n_cells; ++c) {
        double vs = eps_g[c];
        if (V_solid) V_solid[c] = vs;
        double e = 1.0 - vs / vc;
        if (e < eps_min) {
            e = eps_min;
            st.n_clipped_min++;
        } else if (e > eps_max) {
            e = eps_max;
            st.n_clipped_max++;
        }
        eps_g[c] = e;
    }
    st.n_clipped = st.n_clipped_min + st.n_clipped_max;
    if (stats) *stats = st;
    return BFB_OK;
}

/* ---- per-particle cell weights ---- */

int bfb_particle_weights_centre(size_t n_p, const bfb_label *cell, size_t n_cells,
                                size_t *offsets, bfb_label *cells, double *weights)
{
    if (!offsets || (n_p > 0 && (!cell || !cells || !weights))) return BFB_EINVAL;
    size_t q = 0;
    offsets[0] = 0;
    for (size_t i = 0; i < n_p; ++i) {
        if (cell[i] >= 0 && (size_t)cell[i] < n_cells) {
            cells[q] = cell[i];
            weights[q] = 1.0;
            ++q;
        }
        offsets[i + 1] = q;
    }
    return BFB_OK;
}

int bfb_particle_weights_sampled(size_t n_p, const double *x, const double *d_p,
                                 const bfb_label *cell, bfb_locate_fn locate, void *user,
                                 size_t n_cells, size_t *offsets, bfb_label *cells,
                                 double *weights, size_t *n_lost)
{
    if (!offsets || !locate || (n_p > 0 && (!x || !d_p || !cell || !cells || !weights)))
        return BFB_EINVAL;
    size_t q = 0, lost = 0;
    offsets[0] = 0;
    for (size_t i = 0; i < n_p; ++i) {
        size_t n = 0;
        if (!(d_p[i] > 0.0) || !isfinite(d_p[i])) return BFB_EINVAL;
        if (cell[i] < 0 || (size_t)cell[i] >= n_cells ||
            bfb_sphere_sample_fractions(x + 3 * i, d_p[i], cell[i], locate, user,
                                        BFB_SPHERE_QUAD_NPOINTS, cells + q, weights + q,
                                        &n) != BFB_OK) {
            n = 0;
        }
        for (size_t m = 0; m < n; ++m)
            if (cells[q + m] < 0 || (size_t)cells[q + m] >= n_cells) n = 0; /* off the local cells */
        if (n == 0) ++lost;
        q += n;
        offsets[i + 1] = q;
    }
    if (n_lost) *n_lost = lost;
    return BFB_OK;
}

int bfb_voidage_weighted(size_t n_p, const size_t *offsets, const bfb_label *cells,
                         const double *weights, const double *d_p, size_t n_cells,
                         const double *V_c, double eps_min, double eps_max, double *eps_g,
                         double *V_particles, double *solid_scale, bfb_voidage_stats *stats)
{
    if ((n_p > 0 && (!offsets || !d_p || (offsets[n_p] > 0 && (!cells || !weights)))) ||
        (n_cells > 0 && (!V_c || !eps_g)) || !check_bounds(eps_min, eps_max) ||
        !check_cells(n_cells, V_c))
        return BFB_EINVAL;
    for (size_t i = 0; i < n_p; ++i) {
        if (!(d_p[i] > 0.0) || !isfinite(d_p[i]) || offsets[i + 1] < offsets[i]) return BFB_EINVAL;
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q)
            if (cells[q] < 0 || (size_t)cells[q] >= n_cells || !(weights[q] >= 0.0)) return BFB_EINVAL;
    }
    bfb_voidage_stats st;
    memset(&st, 0, sizeof st);
    for (size_t c = 0; c < n_cells; ++c) eps_g[c] = 0.0;
    for (size_t i = 0; i < n_p; ++i) {
        if (offsets[i + 1] == offsets[i]) {
            st.n_particles_lost++;
            continue;
        }
        const double vp = BFB_PI / 6.0 * d_p[i] * d_p[i] * d_p[i];
        for (size_t q = offsets[i]; q < offsets[i + 1]; ++q) eps_g[cells[q]] += weights[q] * vp;
        st.V_solid_m3 += vp;
    }
    if (solid_scale)
        for (size_t c = 0; c < n_cells; ++c) solid_scale[c] = eps_g[c]; /* V_raw, for now */
    finish(n_cells, V_c, eps_min, eps_max, eps_g, V_particles, &st);
    if (solid_scale)
        for (size_t c = 0; c < n_cells; ++c) {
            /* exactly 1 where nothing was clipped */
            const double raw = solid_scale[c], e = 1.0 - raw / V_c[c];
            solid_scale[c] = (raw > 0.0 && (e < eps_min || e > eps_max)) ? (1.0 - eps_g[c]) * V_c[c] / raw : 1.0;
        }
    if (stats) *stats = st;
    return BFB_OK;
}
