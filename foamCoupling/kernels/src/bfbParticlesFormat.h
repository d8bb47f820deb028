/* bfbParticlesFormat.h -- internal to the particle-file writers: the datasets of
 * particles.h5 (one table, read by its HDF5 writer and by the XDMF writer that
 * describes it) and their shared crash-safe file publication. */
#ifndef BFB_PARTICLES_FORMAT_H
#define BFB_PARTICLES_FORMAT_H

#include <stddef.h>

/* One dataset of the format: name, units, integer (int64) or double, columns. */
typedef struct {
    const char *name;
    const char *units;
    int is_int;
    int cols;
} bfb_particles_field_desc;

enum { BFB_PARTICLES_N_FIELDS = 15, BFB_PARTICLES_POSITION_FIELD = 1, BFB_PARTICLES_CELL_FIELD = 14 };

extern const bfb_particles_field_desc bfb_particles_fields[BFB_PARTICLES_N_FIELDS];

/* printf into errmsg (errlen 0 or errmsg NULL: nothing). */
void bfb_particles_message(char *errmsg, size_t errlen, const char *fmt, ...);

/* The folder of `path` (it must exist) and the temporary name beside it.  BFB_OK
 * with *dir and *tmp allocated (free them), else a bfb_status with errmsg set. */
int bfb_particles_target_names(const char *writer, const char *path, char **dir, char **tmp, char *errmsg,
                               size_t errlen);

/* image -> tmp, fsync, rename over path, fsync of dir.  BFB_OK or BFB_EIO. */
int bfb_particles_publish(const char *writer, const char *path, const char *dir, const char *tmp,
                          const void *image, size_t size, char *errmsg, size_t errlen);

#endif
