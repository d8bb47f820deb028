/* bfbParticlesXdmf.h -- XDMF descriptions of particles.h5 files (bfbParticlesH5.h),
 * so that ParaView's "XDMF Reader" (Debian's paraview 5.11) opens a case's particles
 * as points (a Polyvertex topology over 'position') with every other dataset of the
 * format as point data ('velocity' a vector, the others scalars), over time.
 *
 * The XML only points into the HDF5 files ("<time>/particles.h5:/velocity"): no data
 * is copied, and the description is a few kB per time.  One file per case,
 * <case>/particles.xdmf, a temporal collection over every time directory that holds
 * a particles.h5: the coupled solver rewrites it at each write time (and the
 * bfbParticlesXdmf command for any case), outside the time folders, where OpenFOAM's
 * utilities would take it for a field file.  Open it in ParaView beside the case's
 * gas fields (a <case>.foam file) for one scene.
 *
 * Written like particles.h5: temporary file, fsync, rename. */
#ifndef BFB_PARTICLES_XDMF_H
#define BFB_PARTICLES_XDMF_H

#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BFB_PARTICLES_XDMF_FILE_NAME "particles.xdmf"

/* One particles.h5 at one time. */
typedef struct {
    double time;         /* s */
    const char *h5_path; /* the file, relative to the XDMF file's folder */
    size_t n;            /* particles in it */
} bfb_particles_xdmf_entry;

/* Writes `path`: count 1 gives one grid with its time, count > 1 a temporal
 * collection in the order given.  A time without particles gets a grid of no
 * points and no point data (a zero-sized HDF5 reference is not readable).
 * Returns BFB_OK, BFB_EINVAL (path empty, no entries, a time not finite, an
 * h5_path empty) or BFB_EIO (the folder is missing, or writing failed), with one
 * line in errmsg. */
int bfb_particles_xdmf_write(const char *path, const bfb_particles_xdmf_entry *entries, size_t count,
                             char *errmsg, size_t errlen);

/* <case_dir>/particles.xdmf over the time directories of case_dir that hold a
 * particles.h5, in order of time (the files' 'time' attributes).  *times and
 * *last_n (may be NULL) get the number of times and the particles at the last.
 * BFB_OK; BFB_ENOTFOUND when no time directory holds a particles.h5 (nothing is
 * written); BFB_EIO when a file cannot be read or written. */
int bfb_particles_xdmf_write_case(const char *case_dir, size_t *times, size_t *last_n, char *errmsg,
                                  size_t errlen);

#ifdef __cplusplus
}
#endif
#endif /* BFB_PARTICLES_XDMF_H */
