#define _POSIX_C_SOURCE 200809L
#include "bfbRestartFile.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Header flags of LIGGGHTS 3.8 (write_restart.cpp), in the order they are written */
enum {
    F_VERSION, F_SMALLINT, F_TAGINT, F_BIGINT, F_UNITS, F_NTIMESTEP, F_DIMENSION, F_NPROCS,
    F_PROCGRID_0, F_PROCGRID_1, F_PROCGRID_2, F_NEWTON_PAIR, F_NEWTON_BOND, F_XPERIODIC,
    F_YPERIODIC, F_ZPERIODIC, F_BOUNDARY_00, F_BOUNDARY_01, F_BOUNDARY_10, F_BOUNDARY_11,
    F_BOUNDARY_20, F_BOUNDARY_21, F_ATOM_STYLE, F_NATOMS, F_NTYPES, F_NBONDS, F_NBONDTYPES,
    F_BOND_PER_ATOM, F_NANGLES, F_NANGLETYPES, F_ANGLE_PER_ATOM, F_NDIHEDRALS,
    F_NDIHEDRALTYPES, F_DIHEDRAL_PER_ATOM, F_NIMPROPERS, F_NIMPROPERTYPES,
    F_IMPROPER_PER_ATOM, F_BOXLO_0, F_YZ = F_BOXLO_0 + 14
};

/* The longest string a header holds (version, units, atom style): LIGGGHTS writes
 * strlen + 1 of short names; anything longer is not a header. */
enum { MAX_HEADER_STRING = 4096, MIN_ATOM_RECORD = 4 /* length + x, y, z */ };

typedef struct {
    const unsigned char *data;
    size_t size, at;
    int bigint_bytes;
} reader;

static int fail(int status, char *message, size_t size, const char *name, const char *fmt, ...)
{
    if (message && size) {
        int n = snprintf(message, size, "LIGGGHTS restart file %s: ", name);
        if (n >= 0 && (size_t)n < size) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(message + n, size - (size_t)n, fmt, ap);
            va_end(ap);
        }
    }
    return status;
}

static int get_int(reader *r, int *v)
{
    if (r->size - r->at < sizeof(int)) return 0;
    memcpy(v, r->data + r->at, sizeof(int));
    r->at += sizeof(int);
    return 1;
}

static int get_bigint(reader *r, int64_t *v)
{
    if (r->bigint_bytes == 4) {
        int i;
        if (!get_int(r, &i)) return 0;
        *v = i;
        return 1;
    }
    if (r->size - r->at < sizeof(int64_t)) return 0;
    memcpy(v, r->data + r->at, sizeof(int64_t));
    r->at += sizeof(int64_t);
    return 1;
}

static int get_double(reader *r, double *v)
{
    if (r->size - r->at < sizeof(double)) return 0;
    memcpy(v, r->data + r->at, sizeof(double));
    r->at += sizeof(double);
    return 1;
}

/* A header string: int length including the terminating NUL, then the chars.
 * Returns 1 read, 0 past the end, -1 not a string a writer produces. */
static int get_string(reader *r, char *out, size_t out_size)
{
    int n;
    if (!get_int(r, &n)) return 0;
    if (n < 1 || n > MAX_HEADER_STRING) return -1;
    if (r->size - r->at < (size_t)n) return 0;
    const char *s = (const char *)(r->data + r->at);
    if (s[n - 1] != '\0' || memchr(s, '\0', (size_t)n) != s + n - 1) return -1;
    if (out) snprintf(out, out_size, "%s", s);
    r->at += (size_t)n;
    return 1;
}

#define NEED(ok) do { int ok_ = (ok); if (ok_ == 0) goto truncated; if (ok_ < 0) goto corrupt; } while (0)

static int parse_header(reader *r, bfb_restart_info *info, const char *name, char *message,
                        size_t message_size)
{
    int flag, expected = F_VERSION, iv;
    int64_t bv;
    double dv;
    char style[64] = "";
    NEED(get_int(r, &flag));
    if (flag != F_VERSION) {
        return fail(BFB_RESTART_NOT_RESTART, message, message_size, name,
                    "does not start with a LIGGGHTS version entry (first int %d, expected 0): "
                    "not a restart file", flag);
    }
    while (flag >= 0) {
        /* LIGGGHTS writes every flag once, in increasing order (XY.. only if triclinic) */
        if (flag < expected || flag > F_YZ) {
            return fail(BFB_RESTART_CORRUPT, message, message_size, name,
                        "header entry %d at byte %zu out of order or unknown", flag,
                        r->at - sizeof(int));
        }
        expected = flag + 1;
        switch (flag) {
        case F_VERSION: NEED(get_string(r, info->version, sizeof info->version)); break;
        case F_UNITS: NEED(get_string(r, NULL, 0)); break;
        case F_ATOM_STYLE:
            NEED(get_string(r, style, sizeof style));
            snprintf(info->atom_style, sizeof info->atom_style, "%s", style);
            if (!strcmp(style, "hybrid")) {
                int nstyles;
                NEED(get_int(r, &nstyles));
                if (nstyles < 1 || nstyles > 64) goto corrupt;
                for (int k = 0; k < nstyles; ++k) NEED(get_string(r, NULL, 0));
            }
            break;
        case F_BIGINT:
            NEED(get_int(r, &iv));
            if (iv != 4 && iv != 8) goto corrupt;
            r->bigint_bytes = iv;
            break;
        case F_NTIMESTEP: NEED(get_bigint(r, &bv)); info->ntimestep = bv; break;
        case F_NATOMS:
            NEED(get_bigint(r, &bv));
            if (bv < 0) goto corrupt;
            info->natoms = bv;
            break;
        case F_NBONDS: case F_NANGLES: case F_NDIHEDRALS: case F_NIMPROPERS:
            NEED(get_bigint(r, &bv));
            break;
        case F_NPROCS:
            NEED(get_int(r, &iv));
            if (iv < 1) goto corrupt;
            info->nprocs = iv;
            break;
        case F_NTYPES:
            NEED(get_int(r, &iv));
            if (iv < 1) goto corrupt;
            info->ntypes = iv;
            break;
        default:
            if (flag >= F_BOXLO_0) {
                NEED(get_double(r, &dv));
                if (!isfinite(dv)) goto corrupt;
            } else {
                NEED(get_int(r, &iv));
            }
        }
        NEED(get_int(r, &flag));
    }
    if (flag != -1 || info->nprocs < 1 || info->ntypes < 1 || !info->atom_style[0]) goto corrupt;
    return BFB_RESTART_OK;
truncated:
    return fail(BFB_RESTART_TRUNCATED, message, message_size, name,
                "ends inside its header (%zu bytes): the write was cut short", r->size);
corrupt:
    return fail(BFB_RESTART_CORRUPT, message, message_size, name,
                "header entry near byte %zu holds a value no LIGGGHTS writer produces",
                r->at);
}

/* The atom chunks from offset p: nprocs of (int n, n doubles) ending exactly at size. */
static int chunks_end_at_eof(const unsigned char *d, size_t size, size_t p, int nprocs)
{
    for (int k = 0; k < nprocs; ++k) {
        int n;
        if (size - p < sizeof(int)) return 0;
        memcpy(&n, d + p, sizeof n);
        if (n < 0 || (size - p - sizeof(int)) / sizeof(double) < (size_t)n) return 0;
        p += sizeof(int) + (size_t)n * sizeof(double);
    }
    return p == size;
}

/* Atoms in the chunks from p: each record starts with its length in doubles, then x. */
static int64_t count_atoms(const unsigned char *d, size_t p, int nprocs)
{
    int64_t atoms = 0;
    for (int k = 0; k < nprocs; ++k) {
        int n;
        memcpy(&n, d + p, sizeof n);
        p += sizeof(int);
        int m = 0;
        while (m < n) {
            double record[MIN_ATOM_RECORD];
            if (n - m < MIN_ATOM_RECORD) return -1;
            memcpy(record, d + p + (size_t)m * sizeof(double), sizeof record);
            const double len = record[0];
            if (!(len >= MIN_ATOM_RECORD && len <= n - m && len == floor(len))) return -1;
            for (int c = 1; c < MIN_ATOM_RECORD; ++c) {
                if (!isfinite(record[c])) return -1;
            }
            m += (int)len;
            ++atoms;
        }
        p += (size_t)n * sizeof(double);
    }
    return atoms;
}

int bfb_restart_check_bytes(const unsigned char *data, size_t size, const char *name,
                            bfb_restart_info *info_out, char *message, size_t message_size)
{
    bfb_restart_info info;
    memset(&info, 0, sizeof info);
    info.bytes = (int64_t)size;
    info.atoms_offset = -1;
    if (size == 0) {
        if (info_out) *info_out = info;
        return fail(BFB_RESTART_TRUNCATED, message, message_size, name,
                    "is empty (0 bytes): the write was cut short or never happened");
    }
    reader r = {data, size, 0, 8};
    int status = parse_header(&r, &info, name, message, message_size);
    if (status == BFB_RESTART_OK) {
        /* The sections between the header and the atoms are style-specific: find the
         * first offset from which the atom chunks end exactly at the end of the file
         * and hold NATOMS well-formed records. */
        int64_t found = -1;
        for (size_t p = r.at; p + sizeof(int) <= size && found < 0; ++p) {
            if (chunks_end_at_eof(data, size, p, info.nprocs) &&
                count_atoms(data, p, info.nprocs) == info.natoms) {
                found = (int64_t)p;
            }
        }
        if (found < 0) {
            status = fail(BFB_RESTART_TRUNCATED, message, message_size, name,
                          "has a whole header (%lld atoms written by %d rank(s)) but its atom "
                          "data do not end at the end of the file (%zu bytes): the write "
                          "was cut short", (long long)info.natoms, info.nprocs, size);
        }
        info.atoms_offset = found;
    }
    if (info_out) *info_out = info;
    return status;
}

int bfb_restart_check(const char *path, bfb_restart_info *info, char *message,
                      size_t message_size)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        return fail(BFB_RESTART_UNREADABLE, message, message_size, path, "cannot be opened: %s",
                    strerror(errno));
    }
    unsigned char *data = NULL;
    size_t size = 0, capacity = 0;
    for (;;) {
        if (size == capacity) {
            capacity = capacity ? 2 * capacity : (size_t)1 << 20;
            unsigned char *grown = realloc(data, capacity);
            if (!grown) {
                free(data);
                fclose(f);
                return fail(BFB_RESTART_UNREADABLE, message, message_size, path,
                            "out of memory reading it");
            }
            data = grown;
        }
        const size_t got = fread(data + size, 1, capacity - size, f);
        size += got;
        if (got == 0) break;
    }
    const int read_error = ferror(f);
    fclose(f);
    int status;
    if (read_error) {
        status = fail(BFB_RESTART_UNREADABLE, message, message_size, path, "read error");
    } else {
        status = bfb_restart_check_bytes(data, size, path, info, message, message_size);
    }
    free(data);
    return status;
}
