/* The pair sums of fix heat/gran/bfb alone (kernels/heat/bfbHeatPairs.c), without LIGGGHTS:
 * time per pair of each mode combination, four pairs at a time (AVX2) against the scalar
 * loop, side by side in one run; medians of 101 repetitions.  Part of
 * benchmarks/liggghts_heat_cost (not a test).
 *
 *   build/bin/bfbHeatPairsBench > benchmarks/results/liggghts_heat_pairs_kernel.txt
 *
 * The bed: 52 390 particles of the paper (r = 62.5 um) as an fcc crystal of touching
 * spheres compressed by 0.1% (the benchmark's bed before settling), 15 mm x 0.5 mm wide,
 * temperatures 300-700 K; the pair list of the lens (0.2 d_p) with the benchmark's skin.
 * With BED=file the positions come from a LIGGGHTS dump of x y z radius instead (the lines
 * of four numbers; 52 390 of them, radius 62.5 um). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, posix_memalign */
#include "bfbHeatPairs.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double seconds(void)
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

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    enum { ATOMS = 52390, REPEATS = 101 };
    const double r = 6.25e-5, d = 2.0 * r, cell = sqrt(2.0) * d * 0.999; /* m */
    const double inv_c = 1.0 / (1680.0 * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r * 1000.0); /* Table 2, K/J */
    bfb_heat_state *state = NULL;
    bfb_heat_atom *atoms = NULL;
    bfb_heat_sums *sums = NULL;
    if (posix_memalign((void **)&state, 64, sizeof *state * ATOMS) || posix_memalign((void **)&atoms, 64, sizeof *atoms * ATOMS)
        || posix_memalign((void **)&sums, 64, sizeof *sums * ATOMS))
        return 1;
    static const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    const int nx = (int)(0.015 / cell), nz = (int)(0.0005 / cell) + 1;
    unsigned seed = 1u;
    int n = 0;
    for (int j = 0; n < ATOMS; ++j)
        for (int k = 0; k < nz && n < ATOMS; ++k)
            for (int i = 0; i < nx && n < ATOMS; ++i)
                for (int b = 0; b < 4 && n < ATOMS; ++b, ++n) {
                    bfb_heat_state *x = state + n;
                    bfb_heat_atom *a = atoms + n;
                    x->x = (i + basis[b][0]) * cell;
                    x->y = (j + basis[b][1]) * cell;
                    x->z = (k + basis[b][2]) * cell;
                    x->T = 300.0 + 400.0 * uniform(&seed);
                    a->r = r;
                    a->inv_c = inv_c;
                    a->type = 1;
                    a->tag = n + 1;
                }
    const char *bed = getenv("BED");
    if (bed) {
        FILE *f = fopen(bed, "r");
        char line[512];
        n = 0;
        while (f && n < ATOMS && fgets(line, sizeof line, f)) {
            double x, y, z, radius;
            if (sscanf(line, "%lf %lf %lf %lf", &x, &y, &z, &radius) != 4) continue; /* the dump's header */
            if (radius != r) {
                fprintf(stderr, "bfbHeatPairsBench: %s: radius %g m, not %g m\n", bed, radius, r);
                return 1;
            }
            state[n].x = x;
            state[n].y = y;
            state[n].z = z;
            ++n;
        }
        if (f) fclose(f);
        if (n != ATOMS) {
            fprintf(stderr, "bfbHeatPairsBench: %s: %d particles read, %d needed\n", bed, n, ATOMS);
            return 1;
        }
    }
    const bfb_heat_lens lens = {0.2, 1e-4};
    bfb_heat_pgp_table table;
    if (!bfb_heat_pgp_table_build(&table, r, r, &lens, 1e-10)) return 1;
    const double factor[4] = {0.0, 0.0, 0.0, bfb_heat_contact_factor(10.0, 10.0)};
    bfb_pair_list list;
    bfb_pair_list_init(&list);
    if (bfb_pair_list_build(&list, &state[0].x, 4, &atoms[0].r, 4, ATOMS, ATOMS, 0.4, 2.5e-5)) return 1;
    const bfb_heat_particles particles = {state, atoms, NULL}; /* k_g 0.1 W/(m K), the model's */
    printf("bfbHeatPairsBench: %d particles (%s), %d pairs, AVX2 on this CPU: %s; median of %d\n", ATOMS,
           bed ? bed : "fcc", list.n_pairs, bfb_heat_pairs_simd_available() ? "yes" : "no", REPEATS);
    printf("%-22s %14s %14s %8s\n", "modes", "4 at a time", "scalar", "ratio");
    static const struct {
        const char *name;
        int conduction, pgp, exact;
    } modes[] = {{"conduction", 1, 0, 1}, {"pgp", 0, 1, 1}, {"conduction + pgp", 1, 1, 1},
                 {"conduction + pgp euler", 1, 1, 0}};
    for (size_t c = 0; c < sizeof modes / sizeof modes[0]; ++c) {
        double median[2]; /* [0] scalar, [1] four at a time (model.simd) */
        for (int simd = 0; simd <= 1; ++simd) {
            /* one size, one material: as the fix tells the kernel for such a bed */
            const bfb_heat_pairs_model m = {modes[c].conduction, modes[c].pgp, modes[c].exact, BFB_HEAT_CONTACT_PAPER,
                                            factor, 2, lens, 5e-8, 0, &table, NULL, NULL, 0.1, r, inv_c, simd};
            double t[REPEATS];
            for (int k = 0; k < REPEATS; ++k) {
                memset(sums, 0, sizeof *sums * ATOMS);
                const double t0 = seconds();
                bfb_heat_pairs_sum(&m, &particles, list.pairs, list.n_local_pairs, 0, sums);
                t[k] = (seconds() - t0) / list.n_pairs;
            }
            qsort(t, REPEATS, sizeof t[0], by_value);
            median[simd] = t[REPEATS / 2];
        }
        printf("%-22s %11.2f ns %11.2f ns %8.2f\n", modes[c].name, 1e9 * median[1], 1e9 * median[0],
               median[0] / median[1]);
    }
    bfb_pair_list_free(&list);
    bfb_heat_pgp_table_free(&table);
    free(state);
    free(atoms);
    free(sums);
    return 0;
}
