#define _POSIX_C_SOURCE 200809L
#include "mesh.h"
#include "foamio.h"
#include "label.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *mesh_files[5] = {"points", "faces", "owner", "neighbour", "boundary"};

static int read_boundary(foam_stream *s, bfb_mesh *m)
{
    foam_token t;
    if (foam_read_header(s, "polyBoundaryMesh") < 0) return -1;
    if (foam_next(s, &t) < 0) return -1;
    long n = -1;
    if (t.type == FT_NUMBER && t.is_int) {
        if (t.ival < 0 || t.ival > 100000) return foam_fail(s, &t, "a patch count between 0 and 100000");
        n = (long)t.ival;
        if (foam_next(s, &t) < 0) return -1;
    }
    if (t.type != FT_PUNCT || t.punct != '(') return foam_fail(s, &t, "'(' to open the patch list");
    int cap = n > 0 ? (int)n : 8;
    m->patches = calloc((size_t)cap, sizeof(bfb_patch));
    if (!m->patches) return foam_failf(s, "out of memory");
    m->npatches = 0;
    for (;;) {
        if (foam_next(s, &t) < 0) return -1;
        if (t.type == FT_PUNCT && t.punct == ')') break;
        if (t.type != FT_WORD && t.type != FT_STRING) return foam_fail(s, &t, "a patch name or ')'");
        if (m->npatches == cap) {
            bfb_patch *np = realloc(m->patches, sizeof(bfb_patch) * (size_t)cap * 2);
            if (!np) return foam_failf(s, "out of memory");
            m->patches = np; cap *= 2;
        }
        bfb_patch *p = &m->patches[m->npatches];
        memset(p, 0, sizeof *p);
        p->start = -1; p->size = -1;
        snprintf(p->name, sizeof p->name, "%s", t.text);
        if (foam_expect(s, '{') < 0) return -1;
        for (;;) {
            if (foam_next(s, &t) < 0) return -1;
            if (t.type == FT_PUNCT && t.punct == '}') break;
            if (t.type != FT_WORD) return foam_fail(s, &t, "a patch keyword or '}'");
            if (!strcmp(t.text, "type") || !strcmp(t.text, "nFaces") || !strcmp(t.text, "startFace")) {
                char key[16];
                snprintf(key, sizeof key, "%s", t.text);
                foam_token v;
                if (foam_next(s, &v) < 0) return -1;
                if (!strcmp(key, "type")) {
                    if (v.type != FT_WORD) return foam_fail(s, &v, "a patch type");
                    snprintf(p->type, sizeof p->type, "%s", v.text);
                } else {
                    if (v.type != FT_NUMBER || !v.is_int || v.ival < 0 || v.ival > INT32_MAX)
                        return foam_fail(s, &v, "a non-negative integer");
                    if (key[0] == 'n') p->size = (int32_t)v.ival; else p->start = (int32_t)v.ival;
                }
                if (foam_expect(s, ';') < 0) return -1;
            } else if (foam_skip_value(s) < 0) return -1;
        }
        if (p->start < 0 || p->size < 0) return foam_failf(s, "patch '%s' lacks nFaces or startFace", p->name);
        m->npatches++;
    }
    if (n >= 0 && m->npatches != n) return foam_failf(s, "boundary lists %d patches, header count says %ld", m->npatches, n);
    return foam_expect_eof(s);
}

static int read_one(foam_stream *s, int which, bfb_mesh *m)
{
    long n;
    switch (which) {
    case 0:
        if (foam_read_header(s, "vectorField") < 0) return -1;
        if (foam_read_vector_list(s, -1, &m->points, &n) < 0) return -1;
        m->npoints = n;
        break;
    case 1:
        if (foam_read_header(s, "faceList|faceCompactList") < 0) return -1;
        if (foam_read_faces(s, &m->face_off, &m->face_pts, &n) < 0) return -1;
        m->nfaces = n;
        break;
    case 2:
        if (foam_read_header(s, "labelList") < 0) return -1;
        if (foam_read_label_list(s, m->nfaces, &m->owner, &n) < 0) return -1;
        break;
    case 3:
        if (foam_read_header(s, "labelList") < 0) return -1;
        if (foam_read_label_list(s, -1, &m->neighbour, &n) < 0) return -1;
        m->ninternal = n;
        break;
    default:
        return read_boundary(s, m);
    }
    return foam_expect_eof(s);
}

int bfb_mesh_read(const char *case_dir, bfb_mesh *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    char path[1024];
    for (int i = 0; i < 5; i++) {
        foam_stream s;
        snprintf(path, sizeof path, "%s/constant/polyMesh/%s", case_dir, mesh_files[i]);
        if (foam_open(&s, path) < 0) { snprintf(err, errlen, "%s", s.err); foam_close(&s); return -1; }
        int r = read_one(&s, i, m);
        if (r < 0) snprintf(err, errlen, "%s", s.err);
        foam_close(&s);
        if (r < 0) return -1;
    }
    snprintf(m->dir, sizeof m->dir, "%s/constant/polyMesh", case_dir);
    return bfb_mesh_finish(m, err, errlen);
}

int bfb_mesh_read_mem(const void *const data[5], const size_t len[5], bfb_mesh *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    for (int i = 0; i < 5; i++) {
        foam_stream s;
        if (foam_open_mem(&s, mesh_files[i], data[i], len[i]) < 0) { snprintf(err, errlen, "%s", s.err); return -1; }
        int r = read_one(&s, i, m);
        if (r < 0) snprintf(err, errlen, "%s", s.err);
        foam_close(&s);
        if (r < 0) return -1;
    }
    return bfb_mesh_finish(m, err, errlen);
}

int bfb_mesh_finish(bfb_mesh *m, char *err, size_t errlen)
{
    const char *pm = m->dir[0] ? m->dir : "constant/polyMesh";
    if (m->nfaces <= 0) { snprintf(err, errlen, "%s/faces: mesh has no faces", pm); return -1; }
    if (m->ninternal > m->nfaces) { snprintf(err, errlen, "%s/neighbour: %ld entries for %ld faces", pm, m->ninternal, m->nfaces); return -1; }
    for (long i = 0; i < m->face_off[m->nfaces]; i++)
        if (m->face_pts[i] < 0 || m->face_pts[i] >= m->npoints) {
            snprintf(err, errlen, "%s/faces: point label %d out of range [0,%ld)", pm, m->face_pts[i], m->npoints);
            return -1;
        }
    long nc = 0;
    for (long f = 0; f < m->nfaces; f++) {
        if (m->owner[f] < 0) { snprintf(err, errlen, "%s/owner: negative cell label at face %ld", pm, f); return -1; }
        if (m->owner[f] + 1L > nc) nc = m->owner[f] + 1L;
    }
    for (long f = 0; f < m->ninternal; f++) {
        if (m->neighbour[f] < 0) { snprintf(err, errlen, "%s/neighbour: negative cell label at face %ld", pm, f); return -1; }
        if (m->neighbour[f] == m->owner[f]) { snprintf(err, errlen, "%s/neighbour: face %ld has the same owner and neighbour %d", pm, f, m->owner[f]); return -1; }
        if (m->neighbour[f] + 1L > nc) nc = m->neighbour[f] + 1L;
    }
    m->ncells = nc;
    /* Patches must tile the boundary faces [ninternal, nfaces). */
    long next = m->ninternal;
    for (int p = 0; p < m->npatches; p++) {
        bfb_patch *q = &m->patches[p];
        if (q->size == 0) continue;
        if (q->start != next || (long)q->start + q->size > m->nfaces) {
            snprintf(err, errlen, "%s/boundary: patch '%s' (startFace %d, nFaces %d) does not follow on from face %ld of %ld",
                     pm, q->name, q->start, q->size, next, m->nfaces);
            return -1;
        }
        next = (long)q->start + q->size;
    }
    if (next != m->nfaces) {
        snprintf(err, errlen, "%s/boundary: patches cover faces up to %ld, mesh has %ld", pm, next, m->nfaces);
        return -1;
    }

    long nf = m->nfaces, ncl = m->ncells;
    m->face_ctr = malloc(sizeof(double) * 3 * (size_t)nf);
    m->face_area = malloc(sizeof(double) * 3 * (size_t)nf);
    m->cell_ctr = calloc(3 * (size_t)ncl, sizeof(double));
    m->cell_vol = calloc((size_t)ncl, sizeof(double));
    m->cell_min = malloc(sizeof(double) * 3 * (size_t)ncl);
    m->cell_max = malloc(sizeof(double) * 3 * (size_t)ncl);
    double *cest = calloc(3 * (size_t)ncl, sizeof(double));
    int32_t *nfc = calloc((size_t)ncl, sizeof(int32_t));
    if (!m->face_ctr || !m->face_area || !m->cell_ctr || !m->cell_vol || !m->cell_min || !m->cell_max || !cest || !nfc) {
        free(cest); free(nfc);
        snprintf(err, errlen, "out of memory for a mesh of %ld cells", ncl);
        return -1;
    }
    for (long c = 0; c < ncl; c++)
        for (int k = 0; k < 3; k++) { m->cell_min[3 * c + k] = INFINITY; m->cell_max[3 * c + k] = -INFINITY; }

    /* Face centres and area vectors: primitiveMeshFaceCentresAndAreas. A triangle
     * is exact; a polygon is split into triangles about the point average, and
     * the centre is the area-weighted mean of the triangle centres. */
    const double *P = m->points;
    for (long f = 0; f < nf; f++) {
        int32_t a = m->face_off[f], b = m->face_off[f + 1], np = b - a;
        const int32_t *fp = m->face_pts + a;
        double *fc = m->face_ctr + 3 * f, *fa = m->face_area + 3 * f;
        if (np == 3) {
            const double *p0 = P + 3 * fp[0], *p1 = P + 3 * fp[1], *p2 = P + 3 * fp[2];
            double u[3], v[3];
            for (int k = 0; k < 3; k++) { fc[k] = (p0[k] + p1[k] + p2[k]) / 3.0; u[k] = p1[k] - p0[k]; v[k] = p2[k] - p0[k]; }
            fa[0] = 0.5 * (u[1] * v[2] - u[2] * v[1]);
            fa[1] = 0.5 * (u[2] * v[0] - u[0] * v[2]);
            fa[2] = 0.5 * (u[0] * v[1] - u[1] * v[0]);
        } else {
            double est[3] = {0, 0, 0};
            for (int i = 0; i < np; i++) for (int k = 0; k < 3; k++) est[k] += P[3 * fp[i] + k];
            for (int k = 0; k < 3; k++) est[k] /= np;
            double sumN[3] = {0, 0, 0}, sumA = 0, sumAc[3] = {0, 0, 0};
            for (int i = 0; i < np; i++) {
                const double *p = P + 3 * fp[i], *q = P + 3 * fp[(i + 1) % np];
                double c[3], u[3], v[3], n[3];
                for (int k = 0; k < 3; k++) { c[k] = p[k] + q[k] + est[k]; u[k] = q[k] - p[k]; v[k] = est[k] - p[k]; }
                n[0] = u[1] * v[2] - u[2] * v[1];
                n[1] = u[2] * v[0] - u[0] * v[2];
                n[2] = u[0] * v[1] - u[1] * v[0];
                double an = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                for (int k = 0; k < 3; k++) { sumN[k] += n[k]; sumAc[k] += an * c[k]; }
                sumA += an;
            }
            if (sumA < 1e-300) for (int k = 0; k < 3; k++) { fc[k] = est[k]; fa[k] = 0; }
            else for (int k = 0; k < 3; k++) { fc[k] = sumAc[k] / (3.0 * sumA); fa[k] = 0.5 * sumN[k]; }
        }
        int32_t cells[2] = {m->owner[f], f < m->ninternal ? m->neighbour[f] : -1};
        for (int s = 0; s < 2; s++) {
            int32_t c = cells[s];
            if (c < 0) continue;
            for (int k = 0; k < 3; k++) cest[3 * c + k] += fc[k];
            nfc[c]++;
            for (int i = 0; i < np; i++) for (int k = 0; k < 3; k++) {
                double x = P[3 * fp[i] + k];
                if (x < m->cell_min[3 * c + k]) m->cell_min[3 * c + k] = x;
                if (x > m->cell_max[3 * c + k]) m->cell_max[3 * c + k] = x;
            }
        }
    }
    for (long c = 0; c < ncl; c++) {
        if (nfc[c] < 4) {
            snprintf(err, errlen, "%s: cell %ld has %d faces; a closed cell needs at least 4", pm, c, nfc[c]);
            free(cest); free(nfc);
            return -1;
        }
        for (int k = 0; k < 3; k++) cest[3 * c + k] /= nfc[c];
    }
    /* Cell centres and volumes: primitiveMeshCellCentresAndVols. Each face and
     * the estimated centre form a pyramid; the pyramid centroid lies 3/4 of the
     * way from the apex towards the face centre. */
    for (long f = 0; f < nf; f++) {
        const double *fc = m->face_ctr + 3 * f, *fa = m->face_area + 3 * f;
        int32_t o = m->owner[f];
        double d[3], pv, *ce = cest + 3 * o;
        for (int k = 0; k < 3; k++) d[k] = fc[k] - ce[k];
        pv = fa[0] * d[0] + fa[1] * d[1] + fa[2] * d[2];
        for (int k = 0; k < 3; k++) m->cell_ctr[3 * o + k] += pv * (0.75 * fc[k] + 0.25 * ce[k]);
        m->cell_vol[o] += pv;
        if (f < m->ninternal) {
            int32_t n = m->neighbour[f];
            ce = cest + 3 * n;
            for (int k = 0; k < 3; k++) d[k] = ce[k] - fc[k];
            pv = fa[0] * d[0] + fa[1] * d[1] + fa[2] * d[2];
            for (int k = 0; k < 3; k++) m->cell_ctr[3 * n + k] += pv * (0.75 * fc[k] + 0.25 * ce[k]);
            m->cell_vol[n] += pv;
        }
    }
    for (long c = 0; c < ncl; c++) {
        double v = m->cell_vol[c];
        if (fabs(v) > 1e-300) for (int k = 0; k < 3; k++) m->cell_ctr[3 * c + k] /= v;
        else for (int k = 0; k < 3; k++) m->cell_ctr[3 * c + k] = cest[3 * c + k];
        m->cell_vol[c] = v / 3.0;
        if (!(m->cell_vol[c] > 0)) {
            snprintf(err, errlen, "%s: cell %ld has non-positive volume %g (inverted or open cell; check face orientation with checkMesh)",
                     pm, c, m->cell_vol[c]);
            free(cest); free(nfc);
            return -1;
        }
    }
    free(cest); free(nfc);
    return 0;
}

static int cmp_i32(const void *a, const void *b)
{
    int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
    return (x > y) - (x < y);
}

/* cell -> distinct points, via a temporary cell -> faces CSR. Used by
 * -vertexConnectivity (the paper's Fig. 1 stencil: cells sharing a point). */
int bfb_mesh_build_cell_points(bfb_mesh *m, char *err, size_t errlen)
{
    if (m->cp_off) return 0;
    long nc = m->ncells, nf = m->nfaces;
    int32_t *cf_off = calloc((size_t)nc + 1, sizeof(int32_t));
    if (!cf_off) goto oom;
    for (long f = 0; f < nf; f++) {
        cf_off[m->owner[f] + 1]++;
        if (f < m->ninternal) cf_off[m->neighbour[f] + 1]++;
    }
    for (long c = 0; c < nc; c++) cf_off[c + 1] += cf_off[c];
    int32_t *cf = malloc(sizeof(int32_t) * (size_t)(cf_off[nc] ? cf_off[nc] : 1));
    int32_t *fill = malloc(sizeof(int32_t) * (size_t)nc);
    if (!cf || !fill) { free(cf); free(fill); free(cf_off); goto oom; }
    memcpy(fill, cf_off, sizeof(int32_t) * (size_t)nc);
    for (long f = 0; f < nf; f++) {
        cf[fill[m->owner[f]]++] = (int32_t)f;
        if (f < m->ninternal) cf[fill[m->neighbour[f]]++] = (int32_t)f;
    }
    free(fill);
    /* Two passes: count distinct points per cell, then fill. */
    m->cp_off = calloc((size_t)nc + 1, sizeof(int32_t));
    size_t tcap = 64;
    int32_t *tmp = malloc(sizeof(int32_t) * tcap);
    if (!m->cp_off || !tmp) { free(tmp); free(cf); free(cf_off); goto oom; }
    for (int pass = 0; pass < 2; pass++) {
        for (long c = 0; c < nc; c++) {
            size_t k = 0;
            for (int32_t j = cf_off[c]; j < cf_off[c + 1]; j++) {
                int32_t f = cf[j];
                for (int32_t i = m->face_off[f]; i < m->face_off[f + 1]; i++) {
                    if (k == tcap) {
                        int32_t *nt = realloc(tmp, sizeof(int32_t) * tcap * 2);
                        if (!nt) { free(tmp); free(cf); free(cf_off); goto oom; }
                        tmp = nt; tcap *= 2;
                    }
                    tmp[k++] = m->face_pts[i];
                }
            }
            qsort(tmp, k, sizeof(int32_t), cmp_i32);
            size_t u = 0;
            for (size_t i = 0; i < k; i++) if (u == 0 || tmp[i] != tmp[u - 1]) tmp[u++] = tmp[i];
            if (pass == 0) m->cp_off[c + 1] = m->cp_off[c] + (int32_t)u;
            else memcpy(m->cp_pts + m->cp_off[c], tmp, sizeof(int32_t) * u);
        }
        if (pass == 0) {
            m->cp_pts = malloc(sizeof(int32_t) * (size_t)(m->cp_off[nc] ? m->cp_off[nc] : 1));
            if (!m->cp_pts) { free(tmp); free(cf); free(cf_off); goto oom; }
        }
    }
    free(tmp); free(cf); free(cf_off);
    /* Points with the same cells as another point add no connections (the
     * back copies of a one-cell-thick mesh): drop them once here. */
    int32_t *ro, *rp;
    if (bfb_reduce_cell_points(nc, m->npoints, m->cp_off, m->cp_pts, &ro, &rp) < 0) goto oom;
    free(m->cp_off); free(m->cp_pts);
    m->cp_off = ro; m->cp_pts = rp;
    return 0;
oom:
    snprintf(err, errlen, "out of memory building cell-point connectivity");
    return -1;
}

void bfb_mesh_free(bfb_mesh *m)
{
    free(m->points); free(m->face_off); free(m->face_pts); free(m->owner); free(m->neighbour);
    free(m->patches); free(m->face_ctr); free(m->face_area); free(m->cell_ctr); free(m->cell_vol);
    free(m->cell_min); free(m->cell_max); free(m->cp_off); free(m->cp_pts);
    memset(m, 0, sizeof *m);
}

int bfb_mesh_find_patch(const bfb_mesh *m, const char *name)
{
    for (int p = 0; p < m->npatches; p++) if (!strcmp(m->patches[p].name, name)) return p;
    return -1;
}
