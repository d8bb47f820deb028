#include "label.h"

#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

static inline int32_t uf_find(int32_t *p, int32_t x)
{
    while (p[x] != x) {
        p[x] = p[p[x]]; /* path halving */
        x = p[x];
    }
    return x;
}

/* Link the larger root under the smaller, so that every root is the lowest cell
 * index of its set; the compaction pass below relies on that. */
static inline void uf_union(int32_t *p, int32_t a, int32_t b)
{
    a = uf_find(p, a);
    b = uf_find(p, b);
    if (a < b) p[b] = a;
    else if (b < a) p[a] = b;
}

/* Visit the gas cells in increasing order. With GCC/Clang the mask is read
 * eight bytes at a time and the set bytes are found with count-trailing-zeros,
 * which avoids an unpredictable branch per cell at the blob boundaries. The
 * body may use continue (next gas cell). */
#if defined(__GNUC__)
#define FOR_GAS_CELLS(c, mask, n, ...)                                          \
    do {                                                                        \
        long n8_ = (n) & ~7L;                                                   \
        for (long b_ = 0; b_ < n8_; b_ += 8) {                                  \
            uint64_t w_;                                                        \
            memcpy(&w_, (mask) + b_, 8);                                        \
            while (w_) {                                                        \
                long c = b_ + (__builtin_ctzll(w_) >> 3);                        \
                w_ &= w_ - 1;                                                   \
                __VA_ARGS__                                                     \
            }                                                                   \
        }                                                                       \
        for (long c = n8_; c < (n); c++) if ((mask)[c]) { __VA_ARGS__ }         \
    } while (0)
#else
#define FOR_GAS_CELLS(c, mask, n, ...) \
    do { for (long c = 0; c < (n); c++) if ((mask)[c]) { __VA_ARGS__ } } while (0)
#endif

/* mask bytes must be 0 or 1 for FOR_GAS_CELLS; all writers here store a comparison. */
static long compact(long ncells, const uint8_t *restrict mask, int32_t *restrict label, const int32_t *restrict p)
{
    long n = 0;
    /* Every link goes from a larger index to a smaller one, so p[c] < c for a
     * non-root and label[p[c]] already holds the label of c's root: one pass,
     * no find needed. */
    memset(label, 0xff, sizeof(int32_t) * (size_t)ncells);
    FOR_GAS_CELLS(c, mask, ncells, {
        int32_t q = p[c];
        label[c] = (q == c) ? (int32_t)n++ : label[q];
    });
    return n;
}

long bfb_label_faces(long ncells, long ninternal, const int32_t *owner, const int32_t *neighbour,
                     const uint8_t *mask, int32_t *label, int32_t *p)
{
    for (long c = 0; c < ncells; c++) p[c] = (int32_t)c;
    for (long f = 0; f < ninternal; f++) {
        int32_t o = owner[f], n = neighbour[f];
        if (mask[o] && mask[n]) uf_union(p, o, n);
    }
    return compact(ncells, mask, label, p);
}

long bfb_label_points(long ncells, long npoints, const int32_t *cp_off, const int32_t *cp_pts,
                      const uint8_t *mask, int32_t *label, int32_t *p, int32_t *rep)
{
    for (long c = 0; c < ncells; c++) p[c] = (int32_t)c;
    memset(rep, 0xff, sizeof(int32_t) * (size_t)npoints);
    /* rep[pt] is the first gas cell seen at pt; every later gas cell at pt joins it. */
    for (long c = 0; c < ncells; c++) {
        if (!mask[c]) continue;
        for (int32_t j = cp_off[c]; j < cp_off[c + 1]; j++) {
            int32_t q = cp_pts[j];
            if (rep[q] < 0) rep[q] = (int32_t)c;
            else uf_union(p, rep[q], (int32_t)c);
        }
    }
    return compact(ncells, mask, label, p);
}

/* mask[c] = eps[c] > thr. gcc does not vectorise the double -> byte narrowing,
 * so with SSE2 eight comparisons become one 8-bit movemask, expanded to eight
 * 0/1 bytes through a 256-entry table. NaN compares false either way. */
static void threshold(long n, const double *restrict eps, double thr, uint8_t *restrict mask)
{
    long c = 0;
#if defined(__SSE2__)
    uint64_t expand[256];           /* built per call: 256 steps, no shared state */
    for (int b = 0; b < 256; b++) {
        uint64_t v = 0;
        for (int k = 0; k < 8; k++) if (b & (1 << k)) v |= (uint64_t)1 << (8 * k);
        expand[b] = v;
    }
    const __m128d t = _mm_set1_pd(thr);
    for (; c + 8 <= n; c += 8) {
        int b = _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(eps + c), t))
              | _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(eps + c + 2), t)) << 2
              | _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(eps + c + 4), t)) << 4
              | _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(eps + c + 6), t)) << 6;
        memcpy(mask + c, &expand[b], 8);
    }
#endif
    for (; c < n; c++) mask[c] = eps[c] > thr;
}

long bfb_label_lower(long ncells, const int32_t *restrict lo_off, const int32_t *restrict lo_adj,
                     const int32_t *restrict dom, const double *restrict eps, double thr, uint8_t *restrict mask, int32_t *restrict label,
                     int32_t *restrict p)
{
    threshold(ncells, eps, thr, mask);
    /* Raster pass. Only gas cells below c have been given a parent, and only
     * those are looked at, so p needs no initialisation. A gas cell with no gas
     * lower neighbour starts a set; otherwise it joins the lowest root among
     * its gas lower neighbours, which are merged. p[c] < c for a non-root. */
    FOR_GAS_CELLS(c, mask, ncells, {
        int32_t r = -1;
        /* a dominating lower neighbour d (see mark_dominators): when d is gas,
         * every other gas lower neighbour is already in d's set. It is kept out
         * of lo_adj, so the common case reads dom[] alone. */
        if (dom) {
            int32_t d = dom[c];
            if (d >= 0 && mask[d]) { p[c] = uf_find(p, d); continue; }
        }
        for (int32_t j = lo_off[c], je = lo_off[c + 1]; j < je; j++) {
            int32_t b = lo_adj[j];
            if (!mask[b]) continue;
            int32_t rb = uf_find(p, b);
            if (r < 0) r = rb;
            else if (rb < r) { p[r] = rb; r = rb; }
            else if (rb > r) p[rb] = r;
        }
        p[c] = r < 0 ? (int32_t)c : r;
    });
    return compact(ncells, mask, label, p);
}

/* ------------------------------------------------------------ structured grids */

/* Is q among the lower neighbours of c? */
static int has_lower(const int32_t *off, const int32_t *adj, const int32_t *dom, long c, long q)
{
    if (dom && dom[c] == q) return 1;
    for (int32_t j = off[c]; j < off[c + 1]; j++) if (adj[j] == q) return 1;
    return 0;
}

/* Exactly the lower neighbours of an n[0] x n[1] x n[2] raster-ordered grid? */
static int grid_matches(const int32_t *off, const int32_t *adj, const int32_t *dom, const long n[3], int vertex)
{
    const long a = n[0], b = n[1], ab = a * b;
    long c = 0;
    for (long k = 0; k < n[2]; k++)
        for (long j = 0; j < b; j++)
            for (long i = 0; i < a; i++, c++) {
                int32_t want[13];
                int ne = 0;
                /* q = c - (di, dj, dk), lower in raster order */
                for (int dk = 0; dk <= 1; dk++)
                    for (int dj = -1; dj <= 1; dj++)
                        for (int di = -1; di <= 1; di++) {
                            if (dk == 0 && (dj < 0 || (dj == 0 && di <= 0))) continue;
                            if (!vertex && (di != 0) + (dj != 0) + dk != 1) continue;
                            if (i - di < 0 || i - di >= a || j - dj < 0 || j - dj >= b || k - dk < 0) continue;
                            want[ne++] = (int32_t)(c - di - dj * a - dk * ab);
                        }
                int have = (int)(off[c + 1] - off[c]) + (dom && dom[c] >= 0);
                if (have != ne) return 0;
                uint32_t seen = 0;
                for (int32_t jj = off[c] - (dom && dom[c] >= 0); jj < off[c + 1]; jj++) {
                    int32_t q = jj < off[c] ? dom[c] : adj[jj];
                    int t = 0;
                    while (t < ne && want[t] != q) t++;
                    if (t == ne) return 0;
                    seen |= 1u << t;
                }
                if (__builtin_popcount(seen) != ne) return 0;
            }
    return 1;
}

void bfb_grid_free(bfb_grid *g)
{
    free(g->runs); free(g->rowrun); free(g->bits);
    memset(g, 0, sizeof *g);
}

int bfb_grid_detect(long ncells, const int32_t *off, const int32_t *adj, const int32_t *dom, bfb_grid *g)
{
    memset(g, 0, sizeof *g);
    if (ncells < 1 || ncells >= INT32_MAX / 2) return 0;
    /* candidate dimensions: the first cell without its predecessor as a
     * neighbour starts the second row, the first row start without the cell
     * one row back starts the second layer */
    long n[3];
    int vertex = -1;
    /* with point connectivity and rows of two cells the first test finds no
     * row start (the cell two back is always also a neighbour): try 2 then */
    for (int attempt = 0; attempt < 2 && vertex < 0; attempt++) {
        n[0] = ncells;
        if (attempt == 1) n[0] = 2;
        else for (long c = 1; c < ncells; c++) if (!has_lower(off, adj, dom, c, c - 1)) { n[0] = c; break; }
        if (ncells % n[0] || (attempt == 1 && n[0] == ncells)) continue;
        n[1] = ncells / n[0];
        for (long r = 1; r * n[0] < ncells; r++)
            if (!has_lower(off, adj, dom, r * n[0], (r - 1) * n[0])) { n[1] = r; break; }
        if (ncells % (n[0] * n[1])) continue;
        n[2] = ncells / (n[0] * n[1]);
        if (grid_matches(off, adj, dom, n, 0)) vertex = 0;
        else if (grid_matches(off, adj, dom, n, 1)) vertex = 1;
    }
    if (vertex < 0) return 0;
    long rows = n[1] * n[2], nw = (n[0] + 63) / 64;
    g->runs = malloc(sizeof(int32_t) * (size_t)(ncells + rows + 2));
    g->rowrun = malloc(sizeof(int32_t) * (size_t)(rows + 1));
    g->bits = malloc(sizeof(uint64_t) * (size_t)(nw + 1 + 256));
    if (!g->runs || !g->rowrun || !g->bits) { bfb_grid_free(g); return -1; }
    uint64_t *expand = g->bits + nw + 1;
    for (int v = 0; v < 256; v++) {
        uint64_t x = 0;
        for (int k = 0; k < 8; k++) if (v & (1 << k)) x |= (uint64_t)1 << (8 * k);
        expand[v] = x;
    }
    memcpy(g->n, n, sizeof n);
    g->vertex = vertex;
    return 1;
}

/* One row of eps > thr as bits (bits past nx zero), and as bytes when mask is set. */
static inline void row_bits(const double *restrict e, long nx, double thr, uint64_t *restrict bits,
                            uint8_t *restrict mask, const uint64_t *restrict expand)
{
    long w = 0, c = 0;
#if defined(__SSE2__)
    const __m128d t = _mm_set1_pd(thr);
    for (; c + 64 <= nx; c += 64, w++) {
        uint64_t x = 0;
        for (int b = 0; b < 64; b += 8) {
            const double *q = e + c + b;
            unsigned m8 = (unsigned)(_mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(q), t))
                        | _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(q + 2), t)) << 2
                        | _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(q + 4), t)) << 4
                        | _mm_movemask_pd(_mm_cmpgt_pd(_mm_loadu_pd(q + 6), t)) << 6);
            x |= (uint64_t)m8 << b;
            if (mask) memcpy(mask + c + b, &expand[m8], 8);
        }
        bits[w] = x;
    }
#else
    (void)expand;
#endif
    for (; c < nx; c += 64, w++) {
        uint64_t x = 0;
        long lim = nx - c < 64 ? nx - c : 64;
        for (long b = 0; b < lim; b++) {
            uint64_t v = e[c + b] > thr;
            x |= v << b;
            if (mask) mask[c + b] = (uint8_t)v;
        }
        bits[w] = x;
    }
    bits[w] = 0;
}

static inline void uf_unite(int32_t *p, int32_t a, int32_t b)
{
    a = uf_find(p, a);
    b = uf_find(p, b);
    if (a < b) p[b] = a;
    else if (b < a) p[a] = b;
}

/* Join the runs i0..i1 of this row with the overlapping runs q0..q1 of an
 * earlier row. Runs k = [B[2k], B[2k+1]) in columns; ext = 1 widens by one
 * cell (diagonal contact). Both lists are sorted and disjoint with gaps, so
 * the one that ends first can be dropped after each test. */
static inline void join_rows(const int32_t *restrict B, int32_t *restrict p, int32_t i, int32_t i1, int32_t q,
                             int32_t q1, int ext)
{
    while (i < i1 && q < q1) {
        int32_t s = B[2 * i], e = B[2 * i + 1] + ext, qs = B[2 * q], qe = B[2 * q + 1] + ext;
        if (qe <= s) { q++; continue; }
        if (qs >= e) { i++; continue; }
        uf_unite(p, i, q);
        if (qe < e) q++;
        else i++;
    }
}

/* L[a..b) = v; unless exact, by 16-byte stores that may write up to eight cells past b. */
static inline void fill_row(int32_t *restrict L, int32_t a, int32_t b, int32_t v, int exact)
{
#if defined(__SSE2__)
    if (!exact) {
        const __m128i x = _mm_set1_epi32(v);
        _mm_storeu_si128((__m128i *)(L + a), x);          /* most runs are short: no loop test */
        _mm_storeu_si128((__m128i *)(L + a + 4), x);
        for (int32_t c = a + 8; c < b; c += 4) _mm_storeu_si128((__m128i *)(L + c), x);
        return;
    }
#endif
    (void)exact;
    for (int32_t c = a; c < b; c++) L[c] = v;
}

long bfb_label_grid(const bfb_grid *g, const double *restrict eps, double thr, uint8_t *restrict mask,
                    int32_t *restrict label, int32_t *restrict p)
{
    const long nx = g->n[0], ny = g->n[1], nz = g->n[2], nw = (nx + 63) / 64;
    int32_t *restrict B = g->runs, *restrict rr = g->rowrun;
    uint64_t *restrict bits = g->bits;
    const uint64_t *expand = g->bits + nw + 1;
    const int ext = g->vertex;
    int32_t nr = 0;
    long row = 0;
    for (long k = 0; k < nz; k++)
        for (long j = 0; j < ny; j++, row++) {
            row_bits(eps + row * nx, nx, thr, bits, mask ? mask + row * nx : NULL, expand);
            /* run boundaries: the bits that differ from the bit before */
            int32_t m = 2 * nr;
            uint64_t carry = 0;
            for (long w = 0; w < nw; w++) {
                uint64_t x = bits[w], t = x ^ ((x << 1) | carry);
                carry = x >> 63;
                while (t) {
                    B[m++] = (int32_t)(64 * w + __builtin_ctzll(t));
                    t &= t - 1;
                }
            }
            if (m & 1) B[m++] = (int32_t)nx;
            int32_t r0 = nr, r1 = m / 2;
            rr[row] = r0;
            for (int32_t i = r0; i < r1; i++) p[i] = i;
            nr = r1;
            if (r0 == r1) continue;
            if (j > 0) join_rows(B, p, r0, r1, rr[row - 1], r0, ext);
            if (k > 0) {
                long b = row - ny;
                join_rows(B, p, r0, r1, rr[b], rr[b + 1], ext);
                if (ext) {
                    if (j > 0) join_rows(B, p, r0, r1, rr[b - 1], rr[b], 1);
                    if (j + 1 < ny) join_rows(B, p, r0, r1, rr[b + 1], rr[b + 2], 1);
                }
            }
        }
    rr[row] = nr;
    /* Number the sets in run order (= order of their lowest cell): p[k] < k
     * for a non-root, whose root already holds its number. Then write the
     * rows, gaps (-1) and runs in turn, in whole 16-byte stores: a store may
     * run past the end of its gap or run into what is written next, except
     * within eight cells of the end of the array, written cell by cell. */
    long ncomp = 0;
    const long nrows = ny * nz;
    for (long r = 0; r < nrows; r++) {
        int32_t *restrict L = label + r * nx;
        int32_t pos = 0;
        const int last = (r + 1) * nx + 8 > nrows * nx;     /* a store past the row could leave the array */
        for (int32_t i = rr[r]; i < rr[r + 1]; i++) {
            int32_t q = p[i];
            int32_t v = q == i ? (int32_t)ncomp++ : p[q];
            p[i] = v;
            int32_t s = B[2 * i], e = B[2 * i + 1];
            fill_row(L, pos, s, -1, last);
            fill_row(L, s, e, v, last);
            pos = e;
        }
        fill_row(L, pos, (int32_t)nx, -1, last);
    }
    return ncomp;
}

int bfb_lower_from_faces(long ncells, long ninternal, const int32_t *owner, const int32_t *neighbour,
                         int32_t **lo_off, int32_t **lo_adj)
{
    int32_t *off = calloc((size_t)ncells + 1, sizeof(int32_t));
    int32_t *adj = malloc(sizeof(int32_t) * (size_t)(ninternal ? ninternal : 1));
    int32_t *fill = malloc(sizeof(int32_t) * (size_t)(ncells ? ncells : 1));
    if (!off || !adj || !fill) { free(off); free(adj); free(fill); return -1; }
    for (long f = 0; f < ninternal; f++) {
        int32_t hi = owner[f] > neighbour[f] ? owner[f] : neighbour[f];
        off[hi + 1]++;
    }
    for (long c = 0; c < ncells; c++) off[c + 1] += off[c];
    memcpy(fill, off, sizeof(int32_t) * (size_t)ncells);
    for (long f = 0; f < ninternal; f++) {
        int32_t a = owner[f], b = neighbour[f];
        int32_t hi = a > b ? a : b, lo = a > b ? b : a;
        adj[fill[hi]++] = lo;
    }
    free(fill);
    *lo_off = off;
    *lo_adj = adj;
    return 0;
}

/* Number of points two cells share (their point lists sorted ascending). */
static int shared_points(const int32_t *a, int na, const int32_t *b, int nb)
{
    int i = 0, j = 0, k = 0;
    while (i < na && j < nb) {
        if (a[i] < b[j]) i++;
        else if (b[j] < a[i]) j++;
        else { k++; i++; j++; }
    }
    return k;
}

static int cmp_i32(const void *x, const void *y)
{
    int32_t a = *(const int32_t *)x, b = *(const int32_t *)y;
    return (a > b) - (a < b);
}

/* The decision-tree shortcut of raster labelling (Wu, Otoo & Suzuki 2009),
 * for any mesh: a lower neighbour d of c that shares a point with every other
 * lower neighbour of c "dominates" (the cell below in 2-D, the cell beneath in
 * 3-D hexahedra); bfb_label_lower joins c to d alone when d is gas. Candidates are the lower neighbours that
 * share the most points with c (face neighbours). The dominator goes to
 * dom[c] (-1: none) and is removed from c's list, which is compacted in place. */
static int mark_dominators(long ncells, const int32_t *cp_off, const int32_t *cp_pts, int32_t *off, int32_t *adj,
                           int32_t *dom)
{
    long ne = cp_off[ncells];
    int32_t *sp = malloc(sizeof(int32_t) * (size_t)(ne ? ne : 1));
    if (!sp) return -1;
    memcpy(sp, cp_pts, sizeof(int32_t) * (size_t)ne);
    for (long c = 0; c < ncells; c++) qsort(sp + cp_off[c], (size_t)(cp_off[c + 1] - cp_off[c]), sizeof(int32_t), cmp_i32);
    for (long c = 0; c < ncells; c++) {
        int32_t a = off[c], b = off[c + 1];
        dom[c] = -1;
        if (b - a < 2) continue;
        const int32_t *pcs = sp + cp_off[c];
        int npc = cp_off[c + 1] - cp_off[c];
        int best = 0;
        for (int32_t i = a; i < b; i++) {
            int32_t d = adj[i];
            int s = shared_points(pcs, npc, sp + cp_off[d], cp_off[d + 1] - cp_off[d]);
            if (s > best) best = s;
        }
        for (int32_t i = a; i < b; i++) {
            int32_t d = adj[i];
            const int32_t *pd = sp + cp_off[d];
            int npd = cp_off[d + 1] - cp_off[d];
            if (shared_points(pcs, npc, pd, npd) != best) continue;
            int all = 1;
            for (int32_t j = a; j < b && all; j++) {
                if (j == i) continue;
                int32_t e = adj[j];
                all = shared_points(pd, npd, sp + cp_off[e], cp_off[e + 1] - cp_off[e]) > 0;
            }
            if (all) {
                adj[i] = adj[a];
                adj[a] = d;
                dom[c] = d;
                break;
            }
        }
    }
    free(sp);
    /* drop each dominator (moved to the front of its list) from the lists */
    int32_t k = 0, start = 0;
    for (long c = 0; c < ncells; c++) {
        int32_t a = start, b = off[c + 1];
        start = b;
        off[c] = k;
        for (int32_t i = a + (dom[c] >= 0); i < b; i++) adj[k++] = adj[i];
    }
    off[ncells] = k;
    return 0;
}

int bfb_lower_from_points(long ncells, long npoints, const int32_t *cp_off, const int32_t *cp_pts,
                          int32_t **lo_off, int32_t **lo_adj, int32_t **lo_dom)
{
    int32_t *dom = malloc(sizeof(int32_t) * (size_t)(ncells ? ncells : 1));
    /* point -> cells, then for each cell the distinct lower cells at its points
     * (seen[] marks the cells already listed for the current c). */
    long ne = cp_off[ncells];
    int32_t *po = calloc((size_t)npoints + 1, sizeof(int32_t));
    int32_t *pc = malloc(sizeof(int32_t) * (size_t)(ne ? ne : 1));
    int32_t *fill = malloc(sizeof(int32_t) * (size_t)(npoints ? npoints : 1));
    int32_t *seen = malloc(sizeof(int32_t) * (size_t)(ncells ? ncells : 1));
    int32_t *off = calloc((size_t)ncells + 1, sizeof(int32_t));
    int32_t *adj = NULL;
    if (!po || !pc || !fill || !seen || !off || !dom) goto oom;
    for (long j = 0; j < ne; j++) po[cp_pts[j] + 1]++;
    for (long q = 0; q < npoints; q++) po[q + 1] += po[q];
    memcpy(fill, po, sizeof(int32_t) * (size_t)npoints);
    for (long c = 0; c < ncells; c++)
        for (int32_t j = cp_off[c]; j < cp_off[c + 1]; j++) pc[fill[cp_pts[j]]++] = (int32_t)c;
    for (int pass = 0; pass < 2; pass++) {
        memset(seen, 0xff, sizeof(int32_t) * (size_t)ncells);
        long k = 0;
        for (long c = 0; c < ncells; c++) {
            for (int32_t j = cp_off[c]; j < cp_off[c + 1]; j++) {
                int32_t q = cp_pts[j];
                for (int32_t i = po[q]; i < po[q + 1]; i++) {
                    int32_t b = pc[i];
                    if (b >= c) break;          /* pc is ascending per point */
                    if (seen[b] == c) continue;
                    seen[b] = (int32_t)c;
                    if (pass == 1) adj[k] = b;
                    k++;
                }
            }
            if (pass == 0) {
                if (k > INT32_MAX) goto oom;
                off[c + 1] = (int32_t)k;
            }
        }
        if (pass == 0) {
            adj = malloc(sizeof(int32_t) * (size_t)(k ? k : 1));
            if (!adj) goto oom;
        }
    }
    free(po); free(pc); free(fill); free(seen);
    po = pc = fill = seen = NULL;
    if (mark_dominators(ncells, cp_off, cp_pts, off, adj, dom) < 0) goto oom;
    *lo_off = off;
    *lo_adj = adj;
    *lo_dom = dom;
    return 0;
oom:
    free(po); free(pc); free(fill); free(seen); free(off); free(adj); free(dom);
    return -1;
}

int bfb_reduce_cell_points(long ncells, long npoints, const int32_t *cp_off, const int32_t *cp_pts,
                           int32_t **out_off, int32_t **out_pts)
{
    /* point -> cells (cells ascending because c ascends) */
    int32_t *po = calloc((size_t)npoints + 1, sizeof(int32_t));
    int32_t *pc = malloc(sizeof(int32_t) * (size_t)(cp_off[ncells] ? cp_off[ncells] : 1));
    int32_t *fill = malloc(sizeof(int32_t) * (size_t)(npoints ? npoints : 1));
    size_t hsize = 1;
    while (hsize < 2 * (size_t)npoints + 1) hsize <<= 1;
    int32_t *table = malloc(sizeof(int32_t) * hsize);
    uint8_t *keep = malloc((size_t)(npoints ? npoints : 1));
    *out_off = malloc(sizeof(int32_t) * ((size_t)ncells + 1));
    *out_pts = malloc(sizeof(int32_t) * (size_t)(cp_off[ncells] ? cp_off[ncells] : 1));
    if (!po || !pc || !fill || !table || !keep || !*out_off || !*out_pts) {
        free(po); free(pc); free(fill); free(table); free(keep); free(*out_off); free(*out_pts);
        *out_off = *out_pts = NULL;
        return -1;
    }
    for (long j = 0; j < cp_off[ncells]; j++) po[cp_pts[j] + 1]++;
    for (long q = 0; q < npoints; q++) po[q + 1] += po[q];
    memcpy(fill, po, sizeof(int32_t) * (size_t)npoints);
    for (long c = 0; c < ncells; c++)
        for (int32_t j = cp_off[c]; j < cp_off[c + 1]; j++) pc[fill[cp_pts[j]]++] = (int32_t)c;
    /* open-addressing hash set of cell lists; a point whose list is already in
     * the set is redundant */
    memset(table, 0xff, sizeof(int32_t) * hsize);
    for (long q = 0; q < npoints; q++) {
        keep[q] = 1;
        int32_t a = po[q], b = po[q + 1];
        if (a == b) continue;
        uint64_t h = 1469598103934665603ull;
        for (int32_t j = a; j < b; j++) h = (h ^ (uint32_t)pc[j]) * 1099511628211ull;
        size_t slot = (size_t)(h ^ (h >> 29)) & (hsize - 1);
        for (;;) {
            int32_t o = table[slot];
            if (o < 0) { table[slot] = (int32_t)q; break; }
            if (po[o + 1] - po[o] == b - a && !memcmp(pc + po[o], pc + a, sizeof(int32_t) * (size_t)(b - a))) {
                keep[q] = 0;
                break;
            }
            slot = (slot + 1) & (hsize - 1);
        }
    }
    long k = 0;
    (*out_off)[0] = 0;
    for (long c = 0; c < ncells; c++) {
        for (int32_t j = cp_off[c]; j < cp_off[c + 1]; j++) if (keep[cp_pts[j]]) (*out_pts)[k++] = cp_pts[j];
        (*out_off)[c + 1] = (int32_t)k;
    }
    free(po); free(pc); free(fill); free(table); free(keep);
    return 0;
}

long bfb_bubble_from_seed(long ncells, const int32_t *adj_off, const int32_t *adj, const uint8_t *mask,
                          int32_t seed, int32_t *out, uint8_t *visited)
{
    if (seed < 0 || seed >= ncells || !mask[seed]) return 0;
    memset(visited, 0, (size_t)ncells);
    long head = 0, tail = 0;
    out[tail++] = seed;
    visited[seed] = 1;
    while (head < tail) {
        int32_t c = out[head++];
        for (int32_t j = adj_off[c]; j < adj_off[c + 1]; j++) {
            int32_t d = adj[j];
            if (mask[d] && !visited[d]) { visited[d] = 1; out[tail++] = d; }
        }
    }
    return tail;
}
