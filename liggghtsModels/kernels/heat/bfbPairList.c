#include "bfbPairList.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void bfb_pair_list_init(bfb_pair_list *list) { memset(list, 0, sizeof *list); }

void bfb_pair_list_free(bfb_pair_list *list)
{
    free(list->pairs);
    free(list->ghost_pairs);
    free(list->apart_pairs);
    free(list->bin_start);
    free(list->bin_atoms);
    free(list->atom_bin);
    bfb_pair_list_init(list);
}

/* A buffer grown to hold at least 'need' elements of 'size' bytes.  If memory runs out it
 * sets *failed and returns the buffer unchanged (still owned by the list). */
static void *grow(void *buffer, int *capacity, int need, size_t size, int *failed)
{
    if (need <= *capacity) return buffer;
    const int grown = need + need / 2 + 64;
    void *p = realloc(buffer, (size_t)grown * size);
    if (!p) {
        *failed = 1;
        return buffer;
    }
    *capacity = grown;
    return p;
}

static int push(bfb_pair **pairs, int *n, int *capacity, int i, int j)
{
    int failed = 0;
    *pairs = grow(*pairs, capacity, *n + 1, sizeof **pairs, &failed);
    if (failed) return -1;
    (*pairs)[*n].i = i;
    (*pairs)[*n].j = j;
    ++*n;
    return 0;
}

static int bin_of(double x, double lo, double inv_size, int n)
{
    int b = (int)((x - lo) * inv_size);
    return b < 0 ? 0 : b >= n ? n - 1 : b;
}

int bfb_pair_list_build(bfb_pair_list *list, const double *position, int position_stride, const double *radius,
                        int radius_stride, int nlocal, int nall, double reach_extra, double skin)
{
    list->n_pairs = list->n_local_pairs = 0;
    if (nlocal <= 0 || nall <= 0) return 0;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, rmax = 0.0;
    for (int k = 0; k < nall; ++k) {
        const double *p = position + (size_t)k * position_stride, r = radius[(size_t)k * radius_stride];
        for (int d = 0; d < 3; ++d) {
            lo[d] = p[d] < lo[d] ? p[d] : lo[d];
            hi[d] = p[d] > hi[d] ? p[d] : hi[d];
        }
        rmax = r > rmax ? r : rmax;
    }
    /* Bins no smaller than the longest pair distance: all partners of a particle lie in
     * its own and the 26 adjacent bins.  At most about 2 bins per particle (a sparse,
     * spread-out set gets larger bins, which stays correct). */
    double size = (2.0 + reach_extra) * rmax + skin;
    if (!(size > 0.0)) size = 1.0;
    int nb[3];
    for (;;) {
        double total = 1.0;
        for (int d = 0; d < 3; ++d) {
            nb[d] = (int)fmin((hi[d] - lo[d]) / size, 1e6) + 1;
            total *= nb[d];
        }
        if (total <= 2.0 * nall + 64.0) break;
        size *= 1.25;
    }
    const double inv_size = 1.0 / size;
    const int nbins = nb[0] * nb[1] * nb[2];
    int failed = 0;
    list->bin_start = grow(list->bin_start, &list->bins_capacity, nbins + 1, sizeof(int), &failed);
    list->atom_bin = grow(list->atom_bin, &list->atom_bin_capacity, nall, sizeof(int), &failed);
    list->bin_atoms = grow(list->bin_atoms, &list->bin_atoms_capacity, nall, sizeof(int), &failed);
    if (failed) {
        bfb_pair_list_free(list);
        return -1;
    }
    int *const start = list->bin_start, *const atoms = list->bin_atoms, *const atom_bin = list->atom_bin;
    memset(start, 0, (size_t)(nbins + 1) * sizeof(int));
    for (int k = 0; k < nall; ++k) {
        const double *p = position + (size_t)k * position_stride;
        const int b = (bin_of(p[2], lo[2], inv_size, nb[2]) * nb[1] + bin_of(p[1], lo[1], inv_size, nb[1])) * nb[0]
                      + bin_of(p[0], lo[0], inv_size, nb[0]);
        atom_bin[k] = b;
        ++start[b + 1];
    }
    for (int b = 0; b < nbins; ++b) start[b + 1] += start[b];
    /* counting sort; the fill pointer of bin b runs from start[b] (restored below) */
    for (int k = 0; k < nall; ++k) atoms[start[atom_bin[k]]++] = k;
    for (int b = nbins; b > 0; --b) start[b] = start[b - 1];
    start[0] = 0;

    int n_ghost = 0, n_apart = 0;
    for (int i = 0; i < nlocal; ++i) {
        const double *pi = position + (size_t)i * position_stride, ri = radius[(size_t)i * radius_stride];
        const int b = atom_bin[i];
        const int bx = b % nb[0], by = (b / nb[0]) % nb[1], bz = b / (nb[0] * nb[1]);
        for (int z = bz > 0 ? bz - 1 : 0; z <= bz + 1 && z < nb[2]; ++z)
            for (int y = by > 0 ? by - 1 : 0; y <= by + 1 && y < nb[1]; ++y)
                for (int x = bx > 0 ? bx - 1 : 0; x <= bx + 1 && x < nb[0]; ++x) {
                    const int c = (z * nb[1] + y) * nb[0] + x;
                    for (int m = start[c]; m < start[c + 1]; ++m) {
                        const int j = atoms[m];
                        if (j < nlocal && j <= i) continue; /* local pairs once, i < j */
                        const double *pj = position + (size_t)j * position_stride, rj = radius[(size_t)j * radius_stride];
                        const double dx = pi[0] - pj[0], dy = pi[1] - pj[1], dz = pi[2] - pj[2];
                        const double cut = ri + rj + reach_extra * (ri > rj ? ri : rj) + skin;
                        const double rsq = dx * dx + dy * dy + dz * dz, contact = ri + rj;
                        if (rsq >= cut * cut) continue;
                        const int fail = j >= nlocal ? push(&list->ghost_pairs, &n_ghost, &list->ghost_capacity, i, j)
                                         : rsq < contact * contact
                                             ? push(&list->pairs, &list->n_local_pairs, &list->capacity, i, j)
                                             : push(&list->apart_pairs, &n_apart, &list->apart_capacity, i, j);
                        if (fail) {
                            bfb_pair_list_free(list);
                            return -1;
                        }
                    }
                }
    }
    /* the local pairs apart after those in contact, then the local-ghost pairs */
    list->pairs = grow(list->pairs, &list->capacity, list->n_local_pairs + n_apart + n_ghost, sizeof(bfb_pair), &failed);
    if (failed) {
        bfb_pair_list_free(list);
        return -1;
    }
    if (n_apart) memcpy(list->pairs + list->n_local_pairs, list->apart_pairs, (size_t)n_apart * sizeof(bfb_pair));
    list->n_local_pairs += n_apart;
    if (n_ghost) memcpy(list->pairs + list->n_local_pairs, list->ghost_pairs, (size_t)n_ghost * sizeof(bfb_pair));
    list->n_pairs = list->n_local_pairs + n_ghost;
    return 0;
}
