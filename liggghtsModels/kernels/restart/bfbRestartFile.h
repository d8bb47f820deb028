/* bfbRestartFile: is a LIGGGHTS 3.8 restart file whole?
 *
 * LIGGGHTS's read_restart trusts its input: its reads ignore end-of-file, so a file cut
 * anywhere (or an empty one) is read as garbage, and one cut inside the header repeats
 * "Restart file version does not match" forever.  The format has no trailer, so
 * completeness is proven from the structure (write_restart.cpp of LIGGGHTS 3.8):
 *   header    (int flag, value) pairs ending in flag -1; the values' types are fixed
 *             by the flag (string = int length + chars, int, bigint, double); it holds
 *             the atom count NATOMS and the writer's rank count NPROCS;
 *   ...       groups, per-type arrays, force field and fix settings: style-specific;
 *   atoms     NPROCS chunks of (int n, n doubles), one per writing rank, in which each
 *             atom is a record whose first double is its length in doubles.
 * A file is whole when its header parses to its end and NPROCS chunks, whose records
 * add up to exactly NATOMS atoms, end exactly at the end of the file.  A cut file
 * cannot satisfy both: its last chunk is short. */
#ifndef BFB_RESTART_FILE_H
#define BFB_RESTART_FILE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum bfb_restart_status {
    BFB_RESTART_OK = 0,
    BFB_RESTART_UNREADABLE = -1,  /* cannot open or read the file */
    BFB_RESTART_NOT_RESTART = -2, /* does not start as a LIGGGHTS restart file */
    BFB_RESTART_TRUNCATED = -3,   /* ends inside the header or the atom data */
    BFB_RESTART_CORRUPT = -4      /* a value no writer produces */
};

typedef struct {
    int64_t bytes;        /* file size */
    int64_t natoms;       /* atoms in the file (header NATOMS) */
    int64_t ntimestep;    /* LIGGGHTS step at which it was written */
    int nprocs;           /* ranks that wrote it (= atom chunks) */
    int ntypes;
    int64_t atoms_offset; /* byte offset of the first atom chunk */
    char version[128];    /* writer's version string */
    char atom_style[64];
} bfb_restart_info;

/* Checks the restart file at path; fills info (may be NULL) and, on failure, message
 * (naming the file and what is wrong).  Reads the whole file once. */
int bfb_restart_check(const char *path, bfb_restart_info *info, char *message,
                      size_t message_size);

/* The same over bytes already in memory (name is used in messages only). */
int bfb_restart_check_bytes(const unsigned char *data, size_t size, const char *name,
                            bfb_restart_info *info, char *message, size_t message_size);

#ifdef __cplusplus
}
#endif

#endif
