/* OpenFOAM file-format reader, part 2: ASCII and binary lists, faces and the
 * internalField of vol fields, with the physical-range check of foam_range; see foamio.h.
 * Format references: UList::writeEntry (ASCII "N(...)", uniform "N{v}", binary "N("
 * raw bytes ")") and faceCompactList (two lists: offsets then flat point labels). */
#define _POSIX_C_SOURCE 200809L
#include "foamio.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Upper bound on a list size that is not checked against the file size
 * (uniform lists "N{v}"): far above any mesh this tool will see, and small
 * enough that a corrupt size cannot exhaust memory. */
#define FOAM_MAX_UNIFORM 400000000L
#define FOAM_MAX_LIST_BYTES 1073741824.0  /* 1 GiB per list */

void foam_range_text(const foam_range *rg, char *buf, size_t len)
{
    snprintf(buf, len, "%c%.10g, %.10g%c", rg->lo_open ? '(' : '[', rg->lo, rg->hi, rg->hi_open ? ')' : ']');
}

/* Checks (and clips) entry `entry` of value *v against s->range; where: "path:line (byte B)"
 * or "path: byte B" (binary) for the message. 0, or -1 with s->err set. */
static int check_range(foam_stream *s, double *v, long entry, const char *where)
{
    foam_range *rg = s->range;
    if (!rg) return 0;
    double x = *v;
    int below = rg->lo_open ? !(x > rg->lo) : !(x >= rg->lo);
    int above = rg->hi_open ? !(x < rg->hi) : !(x <= rg->hi);
    if (!below && !above) return 0;
    /* a closed end: round-off within the tolerance is clipped onto it */
    if (below && !rg->lo_open && rg->lo - x <= rg->clip_tol) {
        if (rg->lo - x > rg->worst_clip) rg->worst_clip = rg->lo - x;
        *v = rg->lo; rg->n_clipped++;
        return 0;
    }
    if (above && !rg->hi_open && x - rg->hi <= rg->clip_tol) {
        if (x - rg->hi > rg->worst_clip) rg->worst_clip = x - rg->hi;
        *v = rg->hi; rg->n_clipped++;
        return 0;
    }
    char range[96], tol[96] = "";
    foam_range_text(rg, range, sizeof range);
    if (!isfinite(x)) {
        char cell[48] = "every cell (uniform)";
        if (entry >= 0) snprintf(cell, sizeof cell, "cell %ld", entry);
        snprintf(s->err, sizeof s->err, "%s: %s: non-finite value '%g' of the %s; allowed range %s%s%s", where, cell,
                 x, rg->what, range, rg->unit[0] ? " " : "", rg->unit);
        return -1;
    }
    if (rg->clip_tol > 0) snprintf(tol, sizeof tol, "; values within %g of a bound are clipped onto it", rg->clip_tol);
    if (entry >= 0)
        snprintf(s->err, sizeof s->err, "%s: cell %ld: %s %.10g outside the allowed range %s%s%s", where, entry,
                 rg->what, x, range, rg->unit[0] ? " " : "", rg->unit);
    else
        snprintf(s->err, sizeof s->err, "%s: uniform %s %.10g (every cell) outside the allowed range %s%s%s", where,
                 rg->what, x, range, rg->unit[0] ? " " : "", rg->unit);
    snprintf(s->err + strlen(s->err), sizeof s->err - strlen(s->err), "%s", tol);
    return -1;
}

static int check_range_at(foam_stream *s, double *v, long entry, int line, size_t offset)
{
    if (!s->range) return 0;
    char where[600];
    snprintf(where, sizeof where, "%s:%d (byte %zu)", s->path, line, offset);
    return check_range(s, v, entry, where);
}

/* Read a scalar from binary data at pos. */
static double get_scalar(const foam_stream *s, const unsigned char *p)
{
    if (s->scalar_bytes == 8) { double d; memcpy(&d, p, 8); return d; }
    float f; memcpy(&f, p, 4); return f;
}

static int get_label(foam_stream *s, const unsigned char *p, int32_t *out)
{
    if (s->label_bytes == 4) { int32_t v; memcpy(&v, p, 4); *out = v; return 0; }
    int64_t v; memcpy(&v, p, 8);
    if (v < INT32_MIN || v > INT32_MAX) return foam_failf(s, "label %lld does not fit 32 bits", (long long)v);
    *out = (int32_t)v;
    return 0;
}

/* A finite number; entry >= 0 (a field's cell) or -2 (a uniform value): also checked
 * against s->range. */
static int read_number(foam_stream *s, double *v, const char *what, long entry)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_NUMBER) return foam_fail(s, &t, what);
    if (!isfinite(t.num) && s->range && entry != -1) {
        double x = t.num;
        check_range_at(s, &x, entry < 0 ? -1 : entry, t.line, t.offset);     /* refuses it, with the range */
        return -2;
    }
    if (!isfinite(t.num)) {
        snprintf(s->err, sizeof s->err, "%s:%d (byte %zu): non-finite value '%s' (%s)", s->path, t.line, t.offset, t.text, what);
        return -1;
    }
    *v = t.num;
    if (entry == -1 || check_range_at(s, v, entry < 0 ? -1 : entry, t.line, t.offset) == 0) return 0;
    return -2;
}

static int read_int(foam_stream *s, int32_t *v, const char *what)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_NUMBER || !t.is_int || t.ival < INT32_MIN || t.ival > INT32_MAX) return foam_fail(s, &t, what);
    *v = (int32_t)t.ival;
    return 0;
}

/* Generic list reader for ncomp scalars (kind 's') or labels (kind 'l'). */
static int read_list(foam_stream *s, long expected, int ncomp, char kind, void **out, long *nout)
{
    foam_token t;
    *out = NULL;
    if (foam_next(s, &t) < 0) return -1;
    long n = -1;
    if (t.type == FT_NUMBER && t.is_int) {
        if (t.ival < 0) return foam_fail(s, &t, "a non-negative list size");
        if (expected >= 0 && t.ival != expected) {
            snprintf(s->err, sizeof s->err, "%s:%d (byte %zu): list has %lld entries, expected %ld (does the file match the mesh?)",
                     s->path, t.line, t.offset, t.ival, expected);
            return -1;
        }
        if (t.ival > FOAM_MAX_UNIFORM) return foam_fail(s, &t, "a list size below 4e8");
        n = (long)t.ival;
        if (foam_next(s, &t) < 0) return -1;
    }
    if (t.type != FT_PUNCT || (t.punct != '(' && !(t.punct == '{' && n >= 0)))
        return foam_fail(s, &t, n >= 0 ? "'(' or '{' after the list size" : "a list size or '('");
    size_t esz = kind == 's' ? sizeof(double) : sizeof(int32_t);
    const char *what = kind == 's' ? "a number" : "an integer label";
    /* A size the file merely claims (mesh lists have no expected size to check it
     * against) must not decide the allocation alone: cap the list at 1 GiB, far above
     * any mesh this tool is for (1e7 cells need 0.24 GB of points). */
    if (n > 0 && (double)n * ncomp * esz > FOAM_MAX_LIST_BYTES)
        return foam_failf(s, "a list of %ld entries (%.1f GB) exceeds the reader's limit of %.1f GB", n,
                          (double)n * ncomp * esz / 1e9, FOAM_MAX_LIST_BYTES / 1e9);
    if (t.punct == '{') {                                   /* uniform list N{v} */
        void *a = malloc((size_t)(n ? n : 1) * ncomp * esz);
        if (!a) return foam_failf(s, "out of memory for %ld entries", n);
        double v[3] = {0, 0, 0}; int32_t lv = 0;
        size_t value_at = s->pos;                       /* the binary value's offset */
        if (s->binary) {
            size_t need = (size_t)ncomp * (kind == 's' ? (size_t)s->scalar_bytes : (size_t)s->label_bytes);
            if (need > s->len - s->pos) { free(a); return foam_failf(s, "truncated uniform binary list"); }
            if (kind == 's') for (int k = 0; k < ncomp; k++) v[k] = get_scalar(s, s->buf + s->pos + (size_t)k * s->scalar_bytes);
            else if (get_label(s, s->buf + s->pos, &lv) < 0) { free(a); return -1; }
            s->pos += need;
        } else if (kind == 's') {
            if (ncomp == 3 && foam_expect(s, '(') < 0) { free(a); return -1; }
            for (int k = 0; k < ncomp; k++) if (read_number(s, &v[k], what, -2) < 0) { free(a); return -1; }
            if (ncomp == 3 && foam_expect(s, ')') < 0) { free(a); return -1; }
        } else if (read_int(s, &lv, what) < 0) { free(a); return -1; }
        if (kind == 's') {
            for (int k = 0; k < ncomp; k++) {
                if (s->binary && s->range) {
                    char where[600];
                    snprintf(where, sizeof where, "%s: byte %zu", s->path, value_at + (size_t)k * s->scalar_bytes);
                    if (check_range(s, &v[k], -1, where) < 0) { free(a); return -1; }
                }
                if (!isfinite(v[k])) { free(a); return foam_failf(s, "non-finite uniform value"); }
            }
            double *d = a;
            for (long i = 0; i < n; i++) for (int k = 0; k < ncomp; k++) d[i * ncomp + k] = v[k];
        } else {
            int32_t *d = a;
            for (long i = 0; i < n; i++) d[i] = lv;
        }
        if (foam_expect(s, '}') < 0) { free(a); return -1; }
        *out = a; *nout = n;
        return 0;
    }
    if (s->binary) {
        if (n < 0) return foam_failf(s, "binary list without a size");
        size_t es = kind == 's' ? (size_t)s->scalar_bytes * ncomp : (size_t)s->label_bytes;
        if ((size_t)n > (s->len - s->pos) / es)
            return foam_failf(s, "binary list of %ld entries needs %zu bytes, only %zu left (truncated file?)",
                              n, (size_t)n * es, s->len - s->pos);
        void *a = malloc((size_t)(n ? n : 1) * ncomp * esz);
        if (!a) return foam_failf(s, "out of memory for %ld entries", n);
        const unsigned char *p = s->buf + s->pos;
        if (kind == 's') {
            double *d = a;
            if (s->scalar_bytes == 8) memcpy(d, p, (size_t)n * ncomp * 8);
            else for (long i = 0; i < n * ncomp; i++) d[i] = get_scalar(s, p + (size_t)i * 4);
            for (long i = 0; i < n * ncomp; i++) {
                size_t at = s->pos + (size_t)i * s->scalar_bytes;
                if (s->range) {                         /* refuses non-finite values too */
                    char where[600];
                    snprintf(where, sizeof where, "%s: byte %zu", s->path, at);
                    if (check_range(s, &d[i], i / ncomp, where) < 0) { free(a); return -1; }
                }
                if (!isfinite(d[i])) {
                    snprintf(s->err, sizeof s->err, "%s: byte %zu: non-finite value in binary list (entry %ld)", s->path, at, i / ncomp);
                    free(a); return -1;
                }
            }
        } else {
            int32_t *d = a;
            if (s->label_bytes == 4) memcpy(d, p, (size_t)n * 4);
            else for (long i = 0; i < n; i++) if (get_label(s, p + (size_t)i * 8, &d[i]) < 0) { free(a); return -1; }
        }
        for (size_t i = 0; i < (size_t)n * es; i++) if (p[i] == '\n') s->line++;
        s->pos += (size_t)n * es;
        if (foam_expect(s, ')') < 0) { free(a); return -1; }
        *out = a; *nout = n;
        return 0;
    }
    /* ASCII. With a size, every entry needs at least two bytes ("v "), which bounds a corrupt size. */
    if (n >= 0 && (size_t)n > s->len - s->pos + 1)
        return foam_failf(s, "list of %ld entries cannot fit in the %zu bytes left (truncated file?)", n, s->len - s->pos);
    long cap = n >= 0 ? (n ? n : 1) : 1024, cnt = 0;
    void *a = malloc((size_t)cap * ncomp * esz);
    if (!a) return foam_failf(s, "out of memory");
    for (;;) {
        if (n >= 0 && cnt == n) break;
        if (n < 0) {
            foam_token p;
            if (foam_peek(s, &p) < 0) { free(a); return -1; }
            if (p.type == FT_PUNCT && p.punct == ')') break;
            if (cnt == cap) {
                void *na = realloc(a, (size_t)cap * 2 * ncomp * esz);
                if (!na) { free(a); return foam_failf(s, "out of memory"); }
                a = na; cap *= 2;
            }
        }
        if (kind == 's') {
            double *d = (double *)a + (size_t)cnt * ncomp;
            int r;
            if (ncomp == 3 && foam_expect(s, '(') < 0) { free(a); return -1; }
            for (int k = 0; k < ncomp; k++) if ((r = read_number(s, &d[k], what, cnt)) < 0) {
                if (n >= 0 && r == -1) {
                    char tmp[FOAM_ERRLEN];
                    snprintf(tmp, sizeof tmp, "%s (entry %ld of %ld)", s->err, cnt, n);
                    memcpy(s->err, tmp, sizeof tmp);
                }
                free(a); return -1;
            }
            if (ncomp == 3 && foam_expect(s, ')') < 0) { free(a); return -1; }
        } else {
            if (read_int(s, (int32_t *)a + cnt, what) < 0) { free(a); return -1; }
        }
        cnt++;
    }
    if (foam_expect(s, ')') < 0) { free(a); return -1; }
    if (expected >= 0 && cnt != expected) {
        free(a);
        return foam_failf(s, "list has %ld entries, expected %ld (does the file match the mesh?)", cnt, expected);
    }
    *out = a; *nout = cnt;
    return 0;
}

int foam_read_scalar_list(foam_stream *s, long expected, double **out, long *n)
{
    return read_list(s, expected, 1, 's', (void **)out, n);
}

int foam_read_vector_list(foam_stream *s, long expected, double **out, long *n)
{
    return read_list(s, expected, 3, 's', (void **)out, n);
}

int foam_read_label_list(foam_stream *s, long expected, int32_t **out, long *n)
{
    return read_list(s, expected, 1, 'l', (void **)out, n);
}

int foam_read_faces(foam_stream *s, int32_t **offsets, int32_t **pts, long *nfaces)
{
    *offsets = NULL; *pts = NULL;
    if (!strcmp(s->cls, "faceCompactList")) {
        int32_t *off = NULL, *p = NULL; long no = 0, np = 0;
        if (foam_read_label_list(s, -1, &off, &no) < 0) return -1;
        if (no < 1) { free(off); return foam_failf(s, "faceCompactList offsets must have at least one entry"); }
        if (foam_read_label_list(s, -1, &p, &np) < 0) { free(off); return -1; }
        if (off[0] != 0) { free(off); free(p); return foam_failf(s, "faceCompactList offsets must start at 0"); }
        for (long i = 0; i + 1 < no; i++)
            if (off[i + 1] - off[i] < 3) {
                free(off); free(p);
                return foam_failf(s, "face %ld has fewer than 3 points (offsets %d, %d)", i, off[i], off[i + 1]);
            }
        if (off[no - 1] != np) {
            long last = off[no - 1];
            free(off); free(p);
            return foam_failf(s, "faceCompactList offsets end at %ld but there are %ld point labels", last, np);
        }
        *offsets = off; *pts = p; *nfaces = no - 1;
        return 0;
    }
    if (strcmp(s->cls, "faceList")) return foam_failf(s, "faces: class '%s', expected faceList or faceCompactList", s->cls);
    if (s->binary) return foam_failf(s, "binary faceList is not supported (OpenFOAM writes binary faces as faceCompactList)");
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_NUMBER || !t.is_int || t.ival < 0) return foam_fail(s, &t, "the number of faces");
    long n = (long)t.ival;
    if ((size_t)n > s->len - s->pos) return foam_failf(s, "%ld faces cannot fit in the %zu bytes left", n, s->len - s->pos);
    if (foam_expect(s, '(') < 0) return -1;
    int32_t *off = malloc(sizeof(int32_t) * (size_t)(n + 1));
    size_t cap = (size_t)(n ? n : 1) * 4, np = 0;
    int32_t *p = malloc(sizeof(int32_t) * cap);
    if (!off || !p) { free(off); free(p); return foam_failf(s, "out of memory"); }
    off[0] = 0;
    for (long i = 0; i < n; i++) {
        int32_t k = 0;
        if (read_int(s, &k, "the face size") < 0) goto fail;
        if (k < 3) { foam_failf(s, "face %ld has %d points, expected at least 3", i, k); goto fail; }
        if ((size_t)k > s->len - s->pos) { foam_failf(s, "face %ld of %d points is truncated", i, k); goto fail; }
        if (foam_expect(s, '(') < 0) goto fail;
        if (np + (size_t)k > cap) {
            while (np + (size_t)k > cap) cap *= 2;
            int32_t *q = realloc(p, sizeof(int32_t) * cap);
            if (!q) { foam_failf(s, "out of memory"); goto fail; }
            p = q;
        }
        for (int j = 0; j < k; j++) if (read_int(s, &p[np++], "a point label") < 0) goto fail;
        if (foam_expect(s, ')') < 0) goto fail;
        if (np > INT32_MAX) { foam_failf(s, "too many face points"); goto fail; }
        off[i + 1] = (int32_t)np;
    }
    if (foam_expect(s, ')') < 0) goto fail;
    *offsets = off; *pts = p; *nfaces = n;
    return 0;
fail:
    free(off); free(p);
    return -1;
}

int foam_read_field_stream(foam_stream *s, int ncomp, long n, double **out)
{
    *out = NULL;
    if (foam_read_header(s, ncomp == 1 ? "volScalarField" : "volVectorField") < 0) return -1;
    foam_token t;
    double *vals = NULL;
    for (;;) {
        if (foam_next(s, &t) < 0) goto fail;
        if (t.type == FT_EOF) break;
        if (t.type != FT_WORD) { foam_fail(s, &t, "a keyword"); goto fail; }
        if (strcmp(t.text, "internalField")) {
            if (foam_skip_value(s) < 0) goto fail;
            continue;
        }
        if (vals) { foam_fail(s, &t, "a single internalField"); goto fail; }
        if (foam_next(s, &t) < 0) goto fail;
        if (t.type == FT_WORD && !strcmp(t.text, "uniform")) {
            double v[3] = {0, 0, 0};
            if (ncomp == 3 && foam_expect(s, '(') < 0) goto fail;
            for (int k = 0; k < ncomp; k++) if (read_number(s, &v[k], "the uniform value", -2) < 0) goto fail;
            if (ncomp == 3 && foam_expect(s, ')') < 0) goto fail;
            vals = malloc(sizeof(double) * (size_t)(n ? n : 1) * ncomp);
            if (!vals) { foam_failf(s, "out of memory"); goto fail; }
            for (long i = 0; i < n; i++) for (int k = 0; k < ncomp; k++) vals[i * ncomp + k] = v[k];
        } else if (t.type == FT_WORD && !strcmp(t.text, "nonuniform")) {
            if (foam_next(s, &t) < 0) goto fail;
            const char *want = ncomp == 1 ? "List<scalar>" : "List<vector>";
            if (t.type != FT_WORD || strcmp(t.text, want)) { foam_fail(s, &t, want); goto fail; }
            long got;
            if (read_list(s, n, ncomp, 's', (void **)&vals, &got) < 0) goto fail;
        } else {
            foam_fail(s, &t, "'uniform' or 'nonuniform'");
            goto fail;
        }
        if (foam_expect(s, ';') < 0) goto fail;
    }
    if (!vals) { foam_failf(s, "no internalField entry"); goto fail; }
    *out = vals;
    return 0;
fail:
    free(vals);
    return -1;
}

int foam_read_field_checked(const char *path, int ncomp, long n, foam_range *range, double **out, char *err,
                            size_t errlen)
{
    foam_stream s;
    *out = NULL;
    if (range) { range->n_clipped = 0; range->worst_clip = 0; }
    if (foam_open(&s, path) < 0) { snprintf(err, errlen, "%s", s.err); return -1; }
    s.range = range;
    int r = foam_read_field_stream(&s, ncomp, n, out);
    if (r < 0) snprintf(err, errlen, "%s", s.err);
    foam_close(&s);
    return r;
}

int foam_read_field(const char *path, int ncomp, long n, double **out, char *err, size_t errlen)
{
    return foam_read_field_checked(path, ncomp, n, NULL, out, err, errlen);
}
