/* Reader for <time>/particles.h5 (format fixed in issue 5, "Particle output"). */
#ifndef BFB_PARTICLES_H
#define BFB_PARTICLES_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    long n;          /* particles kept: those with a cell of the mesh */
    long n_outside;  /* particles skipped: cell == -1, outside the mesh */
    int64_t *cell;
    double *Re, *Nu, *q_gp, *q_pp, *q_pgp, *q_rad;
} bfb_particles;

/* Returns 0 on success, 1 if the file does not exist, -1 on error (err set).
 * Particles with cell == -1 (the writer's mark for a particle outside the
 * mesh) are dropped from the arrays and counted in n_outside; any other cell
 * outside [0, ncells) is an error. */
int bfb_particles_read(const char *path, long ncells, bfb_particles *p, char *err, size_t errlen);
void bfb_particles_free(bfb_particles *p);

#endif
