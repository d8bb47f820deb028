#define _POSIX_C_SOURCE 199309L
/* The contact kernel alone (bfbLsdContacts.h) on the benchmark bed's geometry: an fcc
 * crystal of touching 0.125 mm spheres (12 contacts each, each pair once in the list as
 * LIGGGHTS's gran list has it) with small random velocities and spins, and a skin of
 * 0.2 d.  Times 'repeat' evaluations of the whole list, scalar and four at a time,
 * interleaved, and prints the median ns per contact of each.
 *
 *   bfbLsdContactsBench [atoms (default 52390)] [repeat (default 41)] [only: scalar|simd]
 *
 * 'only' runs one path (for instruction counts: valgrind --tool=callgrind). */
#include "bfbLsdContacts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double uniform(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

static int compare(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    const int wanted = argc > 1 ? atoi(argv[1]) : 52390, repeat = argc > 2 ? atoi(argv[2]) : 41;
    const char *only = argc > 3 ? argv[3] : "";
    const double R = 6.25e-5, d = 2 * R, skin = 2.5e-5, a = sqrt(2.0) * d;
    /* the bed's box: 15 mm wide, 0.5 mm deep, as high as needed; fcc in lattice order */
    const int nx = (int)(0.015 / a), nz = (int)(0.0005 / a);
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    double *x = malloc(sizeof *x * 3 * (wanted + 4));
    int n = 0;
    for (int iy = 0; n < wanted; ++iy)
        for (int iz = 0; iz < nz && n < wanted; ++iz)
            for (int ix = 0; ix < nx && n < wanted; ++ix)
                for (int b = 0; b < 4 && n < wanted; ++b) {
                    x[3 * n] = (ix + basis[b][0]) * a;
                    x[3 * n + 1] = (iy + basis[b][1]) * a;
                    x[3 * n + 2] = (iz + basis[b][2]) * a;
                    ++n;
                }
    unsigned seed = 11;
    double *v = malloc(sizeof *v * 3 * n), *w = malloc(sizeof *w * 3 * n), *f = calloc(3 * n, sizeof *f);
    double *tq = calloc(3 * n, sizeof *tq), *r = malloc(sizeof *r * n);
    int *type = malloc(sizeof *type * n);
    for (int k = 0; k < n; ++k) {
        r[k] = R;
        type[k] = 1;
        for (int c = 0; c < 3; ++c) {
            x[3 * k + c] *= 1.0 - 1e-4; /* overlaps of 1e-4 d: every lattice neighbour touches */
            v[3 * k + c] = 1e-3 * (uniform(&seed) - 0.5);
            w[3 * k + c] = 10.0 * (uniform(&seed) - 0.5);
        }
    }
    /* half list by brute force over a window of the lattice order (neighbours are within
     * a few lattice layers) */
    int *numneigh = calloc(n, sizeof *numneigh), **firstneigh = malloc(sizeof *firstneigh * n);
    int **firsttouch = malloc(sizeof *firsttouch * n), *ilist = malloc(sizeof *ilist * n);
    double **firsthist = malloc(sizeof *firsthist * n);
    const int window = 4 * nx * nz * 2;
    const double cut = d + skin;
    long pairs = 0;
    for (int i = 0; i < n; ++i) {
        ilist[i] = i;
        int cap = 32;
        firstneigh[i] = malloc(sizeof(int) * cap);
        for (int j = i + 1; j < n && j < i + window; ++j) {
            double rsq = 0.0;
            for (int c = 0; c < 3; ++c) rsq += (x[3 * i + c] - x[3 * j + c]) * (x[3 * i + c] - x[3 * j + c]);
            if (rsq < cut * cut) {
                if (numneigh[i] == cap) firstneigh[i] = realloc(firstneigh[i], sizeof(int) * (cap *= 2));
                firstneigh[i][numneigh[i]++] = j;
            }
        }
        firsttouch[i] = calloc(numneigh[i] + 1, sizeof(int));
        firsthist[i] = calloc(3 * numneigh[i] + 3, sizeof(double));
        pairs += numneigh[i];
    }
    double kn[4] = {1000, 1000, 1000, 1000}, kt[4], en[4], et[4], mu[4];
    for (int p = 0; p < 4; ++p) {
        kt[p] = 2.0 / 7.0 * kn[p];
        en[p] = 3.99e-5;
        et[p] = 2.13e-5;
        mu[p] = 0.3;
    }
    bfb_lsd_atoms atoms = {x, v, w, r, type, f, tq, n, R};
    bfb_lsd_neighbors list = {n, ilist, numneigh, firstneigh, firsttouch, firsthist, 3};
    double *t[2];
    long touching = 0;
    for (int s = 0; s < 2; ++s) t[s] = malloc(sizeof(double) * repeat);
    for (int k = 0; k < repeat; ++k)
        for (int s = 0; s < 2; ++s) {
            if ((!strcmp(only, "scalar") && s == 1) || (!strcmp(only, "simd") && s == 0)) {
                t[s][k] = 1.0;
                continue;
            }
            bfb_lsd_contact_table table = {2, kn, kt, en, et, mu, s, 0, NULL};
            memset(f, 0, sizeof *f * 3 * n);
            memset(tq, 0, sizeof *tq * 3 * n);
            const double t0 = now_s();
            touching = bfb_lsd_contacts_compute(&table, &atoms, &list, 5e-8, 1, NULL, 0);
            t[s][k] = now_s() - t0;
        }
    qsort(t[0], repeat, sizeof(double), compare);
    qsort(t[1], repeat, sizeof(double), compare);
    printf("atoms %d, listed pairs %ld, touching %ld; median of %d: scalar %.2f ns/contact, four at a time %.2f "
           "ns/contact (%s), ratio %.2f\n",
           n, pairs, touching, repeat, 1e9 * t[0][repeat / 2] / touching, 1e9 * t[1][repeat / 2] / touching,
           bfb_lsd_contacts_simd_available() ? "AVX2" : "not available: scalar", t[0][repeat / 2] / t[1][repeat / 2]);
    return 0;
}
