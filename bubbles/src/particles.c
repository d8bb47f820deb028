#define _POSIX_C_SOURCE 200809L
#include "particles.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Read a 1-D dataset of n entries (n < 0: take its length). */
static int read_1d(hid_t f, const char *path, const char *name, hid_t memtype, size_t esz,
                   long *n, void **out, char *err, size_t errlen)
{
    *out = NULL;
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) {
        snprintf(err, errlen, "%s: dataset '%s' missing (format_version 1 requires it)", path, name);
        return -1;
    }
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0) { snprintf(err, errlen, "%s: cannot open dataset '%s'", path, name); return -1; }
    hid_t sp = H5Dget_space(d);
    int rank = H5Sget_simple_extent_ndims(sp);
    hsize_t dims[2] = {0, 0};
    if (rank != 1) {
        H5Sclose(sp); H5Dclose(d);
        snprintf(err, errlen, "%s: dataset '%s' has rank %d, expected 1", path, name, rank);
        return -1;
    }
    H5Sget_simple_extent_dims(sp, dims, NULL);
    H5Sclose(sp);
    if (*n >= 0 && (long)dims[0] != *n) {
        H5Dclose(d);
        snprintf(err, errlen, "%s: dataset '%s' has %llu entries, expected %ld (as 'id')", path, name,
                 (unsigned long long)dims[0], *n);
        return -1;
    }
    *n = (long)dims[0];
    void *buf = malloc(esz * (size_t)(*n ? *n : 1));
    if (!buf) { H5Dclose(d); snprintf(err, errlen, "%s: out of memory", path); return -1; }
    if (*n > 0 && H5Dread(d, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
        free(buf); H5Dclose(d);
        snprintf(err, errlen, "%s: cannot read dataset '%s' as a number", path, name);
        return -1;
    }
    H5Dclose(d);
    *out = buf;
    return 0;
}

/* The quantities read, with their physical range: dimensionless numbers are >= 0, the
 * heat flows (W) have either sign; every value must be finite (the writer never writes
 * NaN, not even for a particle outside the mesh). */
typedef struct { const char *name; double lo; const char *meaning; } particle_quantity;
static const particle_quantity quantities[6] = {
    {"Re_p", 0, "a particle Reynolds number"}, {"Nu_p", 0, "a particle Nusselt number"},
    {"q_gp", -INFINITY, "a heat flow (W)"}, {"q_pp", -INFINITY, "a heat flow (W)"},
    {"q_pgp", -INFINITY, "a heat flow (W)"}, {"q_rad", -INFINITY, "a heat flow (W)"},
};

static int check_quantity(const char *path, const particle_quantity *q, const double *v, const int64_t *id, long n,
                          char *err, size_t errlen)
{
    for (long i = 0; i < n; i++) {
        if (isfinite(v[i]) && v[i] >= q->lo) continue;
        snprintf(err, errlen, "%s: particle %ld (id %lld): %s %.10g outside the allowed range %s%g, inf) (%s)", path, i,
                 (long long)id[i], q->name, v[i], isfinite(q->lo) ? "[" : "(", q->lo, q->meaning);
        return -1;
    }
    return 0;
}

int bfb_particles_read(const char *path, long ncells, bfb_particles *p, char *err, size_t errlen)
{
    struct stat st;
    memset(p, 0, sizeof *p);
    if (stat(path, &st) != 0) return 1;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) { snprintf(err, errlen, "%s: not a readable HDF5 file", path); return -1; }
    long n = -1;
    int64_t *id = NULL;
    int r = read_1d(f, path, "id", H5T_NATIVE_INT64, 8, &n, (void **)&id, err, errlen);
    if (r == 0) r = read_1d(f, path, "cell", H5T_NATIVE_INT64, 8, &n, (void **)&p->cell, err, errlen);
    double **dst[6] = {&p->Re, &p->Nu, &p->q_gp, &p->q_pp, &p->q_pgp, &p->q_rad};
    for (int k = 0; k < 6 && r == 0; k++)
        r = read_1d(f, path, quantities[k].name, H5T_NATIVE_DOUBLE, 8, &n, (void **)dst[k], err, errlen);
    H5Fclose(f);
    for (int k = 0; k < 6 && r == 0; k++) r = check_quantity(path, &quantities[k], *dst[k], id, n, err, errlen);
    free(id);
    if (r < 0) { bfb_particles_free(p); return -1; }
    /* A particle that has left the mesh (cell -1) belongs to no phase: it is
     * skipped and counted, the others are compacted in file order. */
    long kept = 0;
    for (long i = 0; i < n; i++) {
        if (p->cell[i] == -1) { p->n_outside++; continue; }
        if (p->cell[i] < 0 || p->cell[i] >= ncells) {
            snprintf(err, errlen, "%s: particle %ld has cell %lld outside the mesh [0,%ld) (-1 marks a particle outside the mesh)",
                     path, i, (long long)p->cell[i], ncells);
            bfb_particles_free(p);
            return -1;
        }
        if (kept != i) {
            p->cell[kept] = p->cell[i];
            for (int k = 0; k < 6; k++) (*dst[k])[kept] = (*dst[k])[i];
        }
        kept++;
    }
    p->n = kept;
    return 0;
}

void bfb_particles_free(bfb_particles *p)
{
    free(p->cell); free(p->Re); free(p->Nu); free(p->q_gp); free(p->q_pp); free(p->q_pgp); free(p->q_rad);
    memset(p, 0, sizeof *p);
}
