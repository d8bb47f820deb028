/* bfbParticlesH5.h -- writer of the particle output file <case>/<time>/particles.h5.
 *
 * The file is read by bfbBubbles (bubbles/src/particles.c) and by Python
 * (h5py), so its layout is fixed; format_version 1 is:
 *
 *   root attributes  time            double, s (the OpenFOAM time of the directory)
 *                    format_version  64-bit integer, 1
 *   datasets (each with a string attribute "units"), N = number of particles:
 *     id             int64   [N]     "1"     LIGGGHTS atom id
 *     position       double  [N][3]  "m"
 *     velocity       double  [N][3]  "m/s"
 *     diameter       double  [N]     "m"
 *     density        double  [N]     "kg/m3"
 *     temperature    double  [N]     "K"
 *     gas_fraction   double  [N]     "1"     eps_g at the particle
 *     slip_velocity  double  [N]     "m/s"   |u_g - v|
 *     Re_p           double  [N]     "1"
 *     Nu_p           double  [N]     "1"
 *     q_gp, q_pp, q_pgp, q_rad  double [N]  "W"  heat to the particle by
 *                                            gas-particle, particle-particle,
 *                                            particle-gas-particle conduction,
 *                                            radiation
 *     cell           int64   [N]     "1"     cell of the whole (undecomposed)
 *                                            mesh, -1 if outside the mesh
 *
 * Datasets are contiguous, little-endian (H5T_IEEE_F64LE, H5T_STD_I64LE), no
 * compression, no chunking: the file is written once and read whole.  N = 0
 * gives empty datasets of shape (0) and (0, 3).
 *
 * Crash safety: the file is built in memory (HDF5's core driver), written to
 * ".<name>.tmp.<pid>" in the same folder, flushed to disk (fsync) and
 * rename()d over <name>, so a reader sees either the previous complete file
 * or the new complete one, never a partial one.  On any error the temporary
 * file is removed.  A process killed while writing can leave its
 * ".tmp.<pid>" file behind (never the final name).  Memory: about twice the
 * file size during the call, 0.3 kB per particle (16 MB for 5.3e4).
 *
 * Directories: nothing but the file is created.  If the folder of `path` does
 * not exist the call fails with BFB_EIO and says so: the coupled solver calls
 * the writer after runTime.write(), which has made the time directory, and a
 * time directory holding only particles.h5 would be listed by OpenFOAM's
 * utilities as a time without fields.
 *
 * Parallel runs: the file describes all particles of the whole mesh, so one
 * rank (the master, after the gather) writes it, into the case's time folder
 * (not processor*).  Serial HDF5 is not thread-safe: call from one thread.
 */
#ifndef BFB_PARTICLES_H5_H
#define BFB_PARTICLES_H5_H

#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BFB_PARTICLES_H5_FORMAT_VERSION 1
#define BFB_PARTICLES_H5_FILE_NAME "particles.h5"

/* The per-particle arrays, one pointer per dataset, each of n entries
 * (position and velocity: 3 n, x y z of particle 0, then of particle 1, ...).
 * Arrays are borrowed, never modified or kept.
 *
 * Every dataset is required by format_version 1, so a NULL pointer does not
 * drop it: the dataset is written filled with zeros (never NaN), except
 * `cell`, which is filled with -1 ("outside the mesh", which readers skip)
 * because 0 would put every particle in cell 0.  Zero-initialise the struct
 * ({0} in C, {} in C++) and set what you have. */
typedef struct {
    const int64_t *id;
    const double *position;      /* m */
    const double *velocity;      /* m/s */
    const double *diameter;      /* m */
    const double *density;       /* kg/m3 */
    const double *temperature;   /* K */
    const double *gas_fraction;  /* 1 */
    const double *slip_velocity; /* m/s */
    const double *Re_p;          /* 1 */
    const double *Nu_p;          /* 1 */
    const double *q_gp;          /* W */
    const double *q_pp;          /* W */
    const double *q_pgp;         /* W */
    const double *q_rad;         /* W */
    const int64_t *cell;         /* >= -1 */
} bfb_particles_h5_fields;

/* Writes the file `path` (normally "<case>/<time>/particles.h5") for n
 * particles at simulation time `time` (s), replacing any existing file.
 * fields may be NULL (all datasets zero-filled, as above).
 *
 * Returns BFB_OK (0) or a negative bfb_status:
 *   BFB_EINVAL  path NULL or empty, time not finite, a cell value < -1, or
 *               n too large for the file's dimensions;
 *   BFB_EIO     the folder is missing; HDF5 could not build a dataset or
 *               attribute (out of memory); creating, writing (disk full),
 *               fsync or rename of the file failed.
 * On failure errmsg (if errlen > 0) gets one line naming the file, the
 * dataset or attribute that failed if one did, and the reason, e.g.
 *   "particles.h5 writer: 0.1/particles.h5: dataset 'cell': particle 2 has
 *    cell -2 (a cell index >= 0, or -1 outside the mesh)"
 *   "particles.h5 writer: 0.1/particles.h5: temporary file
 *    0.1/.particles.h5.tmp.1234: write failed: No space left on device
 *    (temporary file removed)";
 * on success errmsg is set to "".  HDF5's own error printing is silenced
 * during the call and restored afterwards. */
int bfb_particles_h5_write(const char *path, double time, size_t n,
                           const bfb_particles_h5_fields *fields, char *errmsg,
                           size_t errlen);

/* The number of particles and the time (s) of a particles.h5 file, read from
 * its 'id' dataset and 'time' attribute.  BFB_OK, or BFB_EIO with errmsg naming
 * the file and what could not be read (missing, not HDF5, no 'id'). */
int bfb_particles_h5_info(const char *path, double *time, size_t *n, char *errmsg, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif /* BFB_PARTICLES_H5_H */
