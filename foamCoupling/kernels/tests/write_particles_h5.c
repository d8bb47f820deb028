/* write_particles_h5.c -- bfbWriteParticlesH5Test: writes a particles.h5 of
 * synthetic particles through bfb_particles_h5_write, so that tests of other
 * tools (OpenFOAM utilities, bfbBubbles) exercise the real writer.
 *
 *   bfbWriteParticlesH5Test FILE TIME N [-box x0 y0 z0 x1 y1 z1 nx ny nz]
 *                           [-margin F] [-seed S]
 *
 * Positions are uniform in the box enlarged by F (default 0.1) of its size on
 * every side, so some particles lie outside; `cell` is the blockMesh cell of a
 * single nx x ny x nz hex block (bfb_box_mesh_locate), -1 outside.  The other
 * fields are plausible values of the paper's catalyst (SI units).  Prints
 * "wrote FILE: N particles, K outside the mesh"; exit 1 with the writer's
 * message on failure. */
#define _POSIX_C_SOURCE 200809L
#include "bfbFluidization.h"
#include "bfbLocate.h"
#include "bfbParticlesH5.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long state;
static double urand(void) /* xorshift64*: reproducible for a given -seed */
{
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return (double)((state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static int usage(void)
{
    fprintf(stderr, "usage: bfbWriteParticlesH5Test FILE TIME N [-box x0 y0 z0 x1 y1 z1 nx ny nz] "
                    "[-margin F] [-seed S]\n");
    return 1;
}

int main(int argc, char **argv)
{
    if (argc < 4) return usage();
    const char *path = argv[1];
    double time = atof(argv[2]);
    long nl = atol(argv[3]);
    double lo[3] = {0, 0, 0}, hi[3] = {1e-2, 2e-2, 1e-3}, margin = 0.1;
    long nc[3] = {4, 8, 1};
    state = 0x9E3779B97F4A7C15ULL;
    for (int a = 4; a < argc; ++a) {
        if (!strcmp(argv[a], "-box") && a + 9 < argc) {
            for (int c = 0; c < 3; ++c) lo[c] = atof(argv[++a]);
            for (int c = 0; c < 3; ++c) hi[c] = atof(argv[++a]);
            for (int c = 0; c < 3; ++c) nc[c] = atol(argv[++a]);
        } else if (!strcmp(argv[a], "-margin") && a + 1 < argc) {
            margin = atof(argv[++a]);
        } else if (!strcmp(argv[a], "-seed") && a + 1 < argc) {
            state ^= strtoull(argv[++a], NULL, 10) * 0xD1B54A32D192ED03ULL;
        } else {
            return usage();
        }
    }
    if (nl < 0) return usage();
    size_t n = (size_t)nl;
    bfb_box_mesh box;
    for (int c = 0; c < 3; ++c) {
        box.origin[c] = lo[c];
        box.n[c] = (bfb_label)nc[c];
        box.spacing[c] = (hi[c] - lo[c]) / (double)nc[c];
    }
    if (bfb_box_mesh_check(&box) != BFB_OK) {
        fprintf(stderr, "bfbWriteParticlesH5Test: invalid -box\n");
        return 1;
    }

    int64_t *id = malloc((n + 1) * sizeof *id), *cell = malloc((n + 1) * sizeof *cell);
    double *x = malloc((3 * n + 1) * sizeof *x), *v = malloc((3 * n + 1) * sizeof *v);
    double *s[12];
    int ok = id && cell && x && v;
    for (int k = 0; k < 12; ++k) ok &= (s[k] = malloc((n + 1) * sizeof(double))) != NULL;
    if (!ok) {
        fprintf(stderr, "bfbWriteParticlesH5Test: out of memory\n");
        return 1;
    }
    size_t outside = 0;
    for (size_t i = 0; i < n; ++i) {
        id[i] = (int64_t)i + 1; /* LIGGGHTS ids start at 1 */
        for (int c = 0; c < 3; ++c) {
            double L = hi[c] - lo[c];
            x[3 * i + c] = lo[c] - margin * L + (1 + 2 * margin) * L * urand();
            v[3 * i + c] = 0.2 * (urand() - 0.5); /* m/s */
        }
        cell[i] = bfb_box_mesh_locate(&box, &x[3 * i]);
        outside += cell[i] < 0;
        double eps = 0.4 + 0.6 * urand(), slip = 0.5 * urand();
        double d = 125e-6, rho_g = 0.35, mu_g = 3.2e-5, Pr = 0.7;
        double Re = bfb_particle_reynolds(eps, rho_g, d, slip, mu_g);
        s[0][i] = d;                                  /* diameter, m */
        s[1][i] = 1680.0;                             /* density, kg/m3 */
        s[2][i] = 673.0 + 20.0 * urand();             /* temperature, K */
        s[3][i] = eps;                                /* gas_fraction */
        s[4][i] = slip;                               /* slip_velocity, m/s */
        s[5][i] = Re;                                 /* Re_p */
        s[6][i] = 2.0 + 0.6 * sqrt(Re) * cbrt(Pr);    /* Nu_p, Ranz-Marshall */
        for (int k = 7; k < 11; ++k) s[k][i] = 1e-4 * (urand() - 0.5); /* q_*, W */
    }
    bfb_particles_h5_fields f = {0};
    f.id = id;
    f.position = x;
    f.velocity = v;
    f.diameter = s[0];
    f.density = s[1];
    f.temperature = s[2];
    f.gas_fraction = s[3];
    f.slip_velocity = s[4];
    f.Re_p = s[5];
    f.Nu_p = s[6];
    f.q_gp = s[7];
    f.q_pp = s[8];
    f.q_pgp = s[9];
    f.q_rad = s[10];
    f.cell = cell;
    char msg[1024];
    int rc = bfb_particles_h5_write(path, time, n, &f, msg, sizeof msg);
    if (rc != BFB_OK)
        fprintf(stderr, "bfbWriteParticlesH5Test: %s\n", msg);
    else
        printf("wrote %s: %zu particles, %zu outside the mesh\n", path, n, outside);
    free(id); free(cell); free(x); free(v);
    for (int k = 0; k < 12; ++k) free(s[k]);
    return rc == BFB_OK ? 0 : 1;
}
