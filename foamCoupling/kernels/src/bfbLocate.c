/* bfbLocate.c -- point location on box and face-based polyhedral meshes. */
#include "bfbLocate.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---- box mesh ---- */

int bfb_box_mesh_check(const bfb_box_mesh *m)
{
    if (!m) return BFB_EINVAL;
    double ncells = 1.0;
    for (int a = 0; a < 3; ++a) {
        if (!isfinite(m->origin[a]) || !isfinite(m->spacing[a]) || !(m->spacing[a] > 0.0) ||
            m->n[a] <= 0)
            return BFB_EINVAL;
        ncells *= (double)m->n[a];
    }
    if (ncells > (double)INT32_MAX) return BFB_EINVAL;
    return BFB_OK;
}

bfb_label bfb_box_mesh_n_cells(const bfb_box_mesh *m) { return m->n[0] * m->n[1] * m->n[2]; }

bfb_label bfb_box_mesh_cell_index(const bfb_box_mesh *m, bfb_label i, bfb_label j, bfb_label k)
{
    return i + m->n[0] * (j + m->n[1] * k);
}

void bfb_box_mesh_cell_bounds(const bfb_box_mesh *m, bfb_label cell, double lo[3], double hi[3])
{
    bfb_label ijk[3];
    ijk[0] = cell % m->n[0];
    ijk[1] = (cell / m->n[0]) % m->n[1];
    ijk[2] = cell / (m->n[0] * m->n[1]);
    for (int a = 0; a < 3; ++a) {
        lo[a] = m->origin[a] + ijk[a] * m->spacing[a];
        hi[a] = m->origin[a] + (ijk[a] + 1) * m->spacing[a];
    }
}

bfb_label bfb_box_mesh_locate(const bfb_box_mesh *m, const double x[3])
{
    bfb_label ijk[3];
    for (int a = 0; a < 3; ++a) {
        double top = m->origin[a] + m->n[a] * m->spacing[a];
        /* The negated comparisons also reject NaN. */
        if (!(x[a] >= m->origin[a]) || !(x[a] <= top)) return -1;
        double t = floor((x[a] - m->origin[a]) / m->spacing[a]);
        bfb_label i = (bfb_label)t;
        if (i >= m->n[a]) i = m->n[a] - 1; /* on the maximum boundary */
        if (i < 0) i = 0;
        ijk[a] = i;
    }
    return bfb_box_mesh_cell_index(m, ijk[0], ijk[1], ijk[2]);
}

/* ---- poly mesh ---- */

int bfb_poly_mesh_build_cell_faces(bfb_label n_cells, bfb_label n_faces, bfb_label n_internal,
                                   const bfb_label *owner, const bfb_label *neighbour,
                                   bfb_label *offsets, bfb_label *cell_faces)
{
    if (n_cells < 0 || n_faces < 0 || n_internal < 0 || n_internal > n_faces || !owner ||
        (n_internal > 0 && !neighbour) || !offsets || (n_faces > 0 && !cell_faces))
        return BFB_EINVAL;
    for (bfb_label c = 0; c <= n_cells; ++c) offsets[c] = 0;
    for (bfb_label f = 0; f < n_faces; ++f) {
        if (owner[f] < 0 || owner[f] >= n_cells) return BFB_EINVAL;
        offsets[owner[f] + 1]++;
        if (f < n_internal) {
            if (neighbour[f] < 0 || neighbour[f] >= n_cells) return BFB_EINVAL;
            offsets[neighbour[f] + 1]++;
        }
    }
    for (bfb_label c = 0; c < n_cells; ++c) offsets[c + 1] += offsets[c];
    /* Fill using offsets[c] as a moving cursor, then shift back. */
    for (bfb_label f = 0; f < n_faces; ++f) {
        cell_faces[offsets[owner[f]]++] = f;
        if (f < n_internal) cell_faces[offsets[neighbour[f]]++] = f;
    }
    for (bfb_label c = n_cells; c > 0; --c) offsets[c] = offsets[c - 1];
    offsets[0] = 0;
    return BFB_OK;
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

int bfb_poly_mesh_point_in_cell(const bfb_poly_mesh *m, bfb_label cell, const double x[3],
                                double tol)
{
    if (cell < 0 || cell >= m->n_cells) return 0;
    for (bfb_label k = m->cell_face_offsets[cell]; k < m->cell_face_offsets[cell + 1]; ++k) {
        bfb_label f = m->cell_faces[k];
        const double *Cf = m->face_centres + 3 * (size_t)f;
        const double *Sf = m->face_areas + 3 * (size_t)f;
        double sgn = (m->owner[f] == cell) ? 1.0 : -1.0;
        double r[3] = {x[0] - Cf[0], x[1] - Cf[1], x[2] - Cf[2]};
        double s = sgn * dot3(r, Sf);
        if (!(s <= tol * sqrt(dot3(Sf, Sf)))) return 0; /* also rejects NaN */
    }
    return 1;
}

bfb_label bfb_poly_mesh_locate_brute(const bfb_poly_mesh *m, const double x[3], double tol)
{
    for (bfb_label c = 0; c < m->n_cells; ++c)
        if (bfb_poly_mesh_point_in_cell(m, c, x, tol)) return c;
    return -1;
}

bfb_label bfb_poly_mesh_locate(const bfb_poly_mesh *m, const double x[3], bfb_label start,
                               double tol, int max_steps, bfb_locate_info *info)
{
    bfb_locate_info loc = {0, 0};
    if (max_steps <= 0) max_steps = m->n_cells > 0 ? (int)m->n_cells : 1;
    bfb_label cur = start;
    if (cur >= 0 && cur < m->n_cells) {
        for (int step = 0; step < max_steps; ++step) {
            loc.n_steps++;
            const double *xc = m->cell_centres + 3 * (size_t)cur;
            double dv[3] = {x[0] - xc[0], x[1] - xc[1], x[2] - xc[2]};
            int inside = 1;
            bfb_label exit_face = -1;
            double best = INFINITY;
            for (bfb_label k = m->cell_face_offsets[cur]; k < m->cell_face_offsets[cur + 1]; ++k) {
                bfb_label f = m->cell_faces[k];
                const double *Cf = m->face_centres + 3 * (size_t)f;
                const double *Sf = m->face_areas + 3 * (size_t)f;
                double n[3];
                double sgn = (m->owner[f] == cur) ? 1.0 : -1.0;
                for (int a = 0; a < 3; ++a) n[a] = sgn * Sf[a];
                double r[3] = {x[0] - Cf[0], x[1] - Cf[1], x[2] - Cf[2]};
                if (!(dot3(r, n) <= tol * sqrt(dot3(n, n)))) inside = 0;
                /* Line x(l) = xc + l dv leaves through face f at
                 * l = (Cf - xc).n / dv.n if dv.n > 0; the exit face is the
                 * first one crossed. */
                double den = dot3(dv, n);
                if (den > 0.0) {
                    double cfx[3] = {Cf[0] - xc[0], Cf[1] - xc[1], Cf[2] - xc[2]};
                    double lam = dot3(cfx, n) / den;
                    if (lam < best) {
                        best = lam;
                        exit_face = f;
                    }
                }
            }
            if (inside) {
                if (info) *info = loc;
                return cur;
            }
            /* A boundary exit means the point is outside the domain -- or the
             * domain is non-convex; the brute-force search decides. */
            if (exit_face < 0 || exit_face >= m->n_internal_faces) break;
            cur = (m->owner[exit_face] == cur) ? m->neighbour[exit_face] : m->owner[exit_face];
        }
    }
    loc.used_fallback = 1;
    bfb_label c = bfb_poly_mesh_locate_brute(m, x, tol);
    if (info) *info = loc;
    return c;
}

size_t bfb_poly_mesh_locate_particles(const bfb_poly_mesh *m, size_t n, const double *x,
                                      bfb_label *cell, double tol, size_t *n_steps,
                                      size_t *n_fallback)
{
    size_t lost = 0, steps = 0, fb = 0;
    for (size_t i = 0; i < n; ++i) {
        bfb_locate_info info;
        cell[i] = bfb_poly_mesh_locate(m, x + 3 * i, cell[i], tol, 0, &info);
        steps += (size_t)info.n_steps;
        fb += (size_t)info.used_fallback;
        if (cell[i] < 0) lost++;
    }
    if (n_steps) *n_steps = steps;
    if (n_fallback) *n_fallback = fb;
    return lost;
}

/* ---- box -> poly ---- */

int bfb_poly_mesh_from_box(const bfb_box_mesh *b, bfb_poly_mesh_owned *out)
{
    if (!out) return BFB_EINVAL;
    memset(out, 0, sizeof *out);
    if (bfb_box_mesh_check(b) != BFB_OK) return BFB_EINVAL;
    const bfb_label nx = b->n[0], ny = b->n[1], nz = b->n[2];
    const size_t nc = (size_t)nx * ny * nz;
    const size_t nint = (size_t)(nx - 1) * ny * nz + (size_t)nx * (ny - 1) * nz +
                        (size_t)nx * ny * (nz - 1);
    const size_t nbnd = 2 * ((size_t)ny * nz + (size_t)nx * nz + (size_t)nx * ny);
    const size_t nf = nint + nbnd;
    if (nf + nint > (size_t)INT32_MAX) return BFB_EINVAL;

    /* One block: doubles first (alignment), then labels. */
    size_t nd = 3 * nf + 3 * nf + 3 * nc;
    size_t nl = nf + nint + (nc + 1) + (nf + nint);
    char *blk = malloc(nd * sizeof(double) + nl * sizeof(bfb_label));
    if (!blk) return BFB_EINVAL;
    double *Cf = (double *)blk, *Sf = Cf + 3 * nf, *C = Sf + 3 * nf;
    bfb_label *own = (bfb_label *)(C + 3 * nc), *nei = own + nf, *off = nei + nint,
              *cf = off + nc + 1;

    const double *h = b->spacing;
    const double area[3] = {h[1] * h[2], h[0] * h[2], h[0] * h[1]};
    size_t f = 0;
    for (bfb_label k = 0; k < nz; ++k)
        for (bfb_label j = 0; j < ny; ++j)
            for (bfb_label i = 0; i < nx; ++i) {
                bfb_label c = bfb_box_mesh_cell_index(b, i, j, k);
                double lo[3], hi[3];
                bfb_box_mesh_cell_bounds(b, c, lo, hi);
                for (int a = 0; a < 3; ++a) C[3 * c + a] = 0.5 * (lo[a] + hi[a]);
            }
    /* Internal faces in upper-triangular order: by owner, then neighbour. */
    for (bfb_label c = 0; c < (bfb_label)nc; ++c) {
        bfb_label i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
        bfb_label ijk[3] = {i, j, k};
        const bfb_label stride[3] = {1, nx, nx * ny};
        for (int a = 0; a < 3; ++a) {
            if (ijk[a] + 1 >= b->n[a]) continue;
            own[f] = c;
            nei[f] = c + stride[a];
            for (int q = 0; q < 3; ++q) {
                Cf[3 * f + q] = C[3 * c + q];
                Sf[3 * f + q] = 0.0;
            }
            Cf[3 * f + a] = b->origin[a] + (ijk[a] + 1) * h[a];
            Sf[3 * f + a] = area[a];
            f++;
        }
    }
    /* Boundary faces: for each axis, the min side then the max side. */
    for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side)
            for (bfb_label c = 0; c < (bfb_label)nc; ++c) {
                bfb_label ijk[3] = {c % nx, (c / nx) % ny, c / (nx * ny)};
                if (ijk[a] != (side ? b->n[a] - 1 : 0)) continue;
                own[f] = c;
                for (int q = 0; q < 3; ++q) {
                    Cf[3 * f + q] = C[3 * c + q];
                    Sf[3 * f + q] = 0.0;
                }
                Cf[3 * f + a] = b->origin[a] + (side ? b->n[a] : 0) * h[a];
                Sf[3 * f + a] = side ? area[a] : -area[a];
                f++;
            }
    bfb_poly_mesh_build_cell_faces((bfb_label)nc, (bfb_label)nf, (bfb_label)nint, own, nei, off, cf);

    out->storage = blk;
    out->mesh.n_cells = (bfb_label)nc;
    out->mesh.n_faces = (bfb_label)nf;
    out->mesh.n_internal_faces = (bfb_label)nint;
    out->mesh.owner = own;
    out->mesh.neighbour = nei;
    out->mesh.face_centres = Cf;
    out->mesh.face_areas = Sf;
    out->mesh.cell_centres = C;
    out->mesh.cell_face_offsets = off;
    out->mesh.cell_faces = cf;
    return BFB_OK;
}

void bfb_poly_mesh_owned_free(bfb_poly_mesh_owned *p)
{
    if (!p) return;
    free(p->storage);
    memset(p, 0, sizeof *p);
}

/* ---- callbacks ---- */

bfb_label bfb_locate_fn_box(const double x[3], bfb_label hint, void *user)
{
    (void)hint; /* O(1) without it */
    return bfb_box_mesh_locate((const bfb_box_mesh *)user, x);
}

bfb_label bfb_locate_fn_poly(const double x[3], bfb_label hint, void *user)
{
    const bfb_poly_locator *L = (const bfb_poly_locator *)user;
    return bfb_poly_mesh_locate(L->mesh, x, hint, L->tol_m, 0, NULL);
}
