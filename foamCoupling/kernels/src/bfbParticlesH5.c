/* bfbParticlesH5.c -- writer of <case>/<time>/particles.h5 (format in
 * bfbParticlesH5.h).  Temporary file + fsync + rename, so that a reader never
 * sees a partial file; every failure removes the temporary file. */
#define _POSIX_C_SOURCE 200809L
#include "bfbParticlesH5.h"
#include "bfbParticlesFormat.h"

#include <hdf5.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The format's datasets, in file order (bfbParticlesFormat.h). */
const bfb_particles_field_desc bfb_particles_fields[BFB_PARTICLES_N_FIELDS] = {
    {"id", "1", 1, 1},
    {"position", "m", 0, 3},
    {"velocity", "m/s", 0, 3},
    {"diameter", "m", 0, 1},
    {"density", "kg/m3", 0, 1},
    {"temperature", "K", 0, 1},
    {"gas_fraction", "1", 0, 1},
    {"slip_velocity", "m/s", 0, 1},
    {"Re_p", "1", 0, 1},
    {"Nu_p", "1", 0, 1},
    {"q_gp", "W", 0, 1},
    {"q_pp", "W", 0, 1},
    {"q_pgp", "W", 0, 1},
    {"q_rad", "W", 0, 1},
    {"cell", "1", 1, 1},
};
#define FIELDS bfb_particles_fields
#define set_msg bfb_particles_message
#define N_FIELDS BFB_PARTICLES_N_FIELDS
#define CELL_FIELD BFB_PARTICLES_CELL_FIELD
typedef bfb_particles_field_desc field_desc;

void bfb_particles_message(char *errmsg, size_t errlen, const char *fmt, ...)
{
    if (!errmsg || errlen == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(errmsg, errlen, fmt, ap);
    va_end(ap);
}

/* The innermost entry of HDF5's error stack is the most specific one (e.g.
 * "unable to open file: ... errno = 13, error message = 'Permission denied'"),
 * which is what a user needs to see; the outer ones only repeat the API call. */
static herr_t first_error(unsigned n, const H5E_error2_t *e, void *data)
{
    if (n == 0 && e->desc) snprintf((char *)data, 256, "%s", e->desc);
    return 0;
}

static void h5_reason(char reason[256])
{
    reason[0] = '\0';
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, first_error, reason);
    H5Eclear2(H5E_DEFAULT);
    if (!reason[0]) snprintf(reason, 256, "HDF5 gave no reason");
}

static int write_units(hid_t obj, const char *units)
{
    /* A scalar variable-length UTF-8 string: what h5py writes for
     * attrs["units"] = "m" and reads back as a Python str (a fixed-length
     * string would come back as bytes). */
    hid_t t = H5Tcopy(H5T_C_S1);
    if (t < 0) return -1;
    int ok = H5Tset_size(t, H5T_VARIABLE) >= 0 && H5Tset_cset(t, H5T_CSET_UTF8) >= 0;
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = ok && sp >= 0 ? H5Acreate2(obj, "units", t, sp, H5P_DEFAULT, H5P_DEFAULT) : -1;
    ok = a >= 0 && H5Awrite(a, t, &units) >= 0;
    if (a >= 0 && H5Aclose(a) < 0) ok = 0;
    if (sp >= 0) H5Sclose(sp);
    H5Tclose(t);
    return ok ? 0 : -1;
}

static int write_root_attr(hid_t f, const char *name, hid_t ftype, hid_t mtype, const void *v)
{
    hid_t sp = H5Screate(H5S_SCALAR);
    if (sp < 0) return -1;
    hid_t a = H5Acreate2(f, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT);
    int ok = a >= 0 && H5Awrite(a, mtype, v) >= 0;
    if (a >= 0 && H5Aclose(a) < 0) ok = 0;
    H5Sclose(sp);
    return ok ? 0 : -1;
}

/* One dataset; data NULL: allocated at creation and filled (fill_int or 0.0),
 * so no zero buffer of n entries has to be allocated and the bytes are really
 * in the file (readers of any HDF5 version see the values). */
static int write_dataset(hid_t f, const field_desc *d, size_t n, const void *data,
                         long long fill_int, const char **stage)
{
    hsize_t dims[2] = {(hsize_t)n, (hsize_t)d->cols};
    hid_t ftype = d->is_int ? H5T_STD_I64LE : H5T_IEEE_F64LE;
    hid_t mtype = d->is_int ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
    int64_t ifill = (int64_t)fill_int;
    double dfill = 0.0;
    int ok = 1;
    hid_t sp = -1, dcpl = -1, ds = -1;

    *stage = "create failed";
    sp = H5Screate_simple(d->cols > 1 ? 2 : 1, dims, NULL);
    dcpl = H5Pcreate(H5P_DATASET_CREATE);
    ok = sp >= 0 && dcpl >= 0;
    if (ok && !data)
        ok = H5Pset_fill_value(dcpl, mtype, d->is_int ? (const void *)&ifill : (const void *)&dfill) >= 0 &&
             H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_EARLY) >= 0 &&
             H5Pset_fill_time(dcpl, H5D_FILL_TIME_ALLOC) >= 0;
    if (ok) ds = H5Dcreate2(f, d->name, ftype, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    ok = ok && ds >= 0;
    if (ok && data && n > 0) {
        *stage = "write failed";
        ok = H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
    }
    if (ok) {
        *stage = "writing its 'units' attribute failed";
        ok = write_units(ds, d->units) == 0;
    }
    if (ds >= 0 && H5Dclose(ds) < 0 && ok) {
        *stage = "close failed";
        ok = 0;
    }
    if (dcpl >= 0) H5Pclose(dcpl);
    if (sp >= 0) H5Sclose(sp);
    return ok ? 0 : -1;
}

/* Bytes of a file of n particles: 19 numbers of 8 bytes each, plus the
 * metadata (superblock, 15 object headers with their attributes: a few KiB). */
#define BYTES_PER_PARTICLE (19 * 8)
#define METADATA_BYTES 65536

/* Builds the whole file in memory with HDF5's core driver (no backing store)
 * and hands back its image.  HDF5 thus never touches the disk: an I/O error
 * (full disk, quota) can only happen in write_file() below, where it is
 * handled by plain POSIX calls.  (With HDF5 1.10's sec2 driver, a flush that
 * fails in H5Fclose leaves the file half-closed inside the library, which
 * then crashes at exit.)  The price is about twice the file size in memory
 * for the moment of the call: 0.3 kB per particle, 16 MB for the paper's
 * 5.3e4 particles.  Returns 0, or -1 with *what, *stage and reason set. */
static int build_image(const char *name, double time, size_t n, const void *const data[N_FIELDS],
                       void **image, size_t *size, const char **what, char dname[64],
                       const char **stage, char reason[256])
{
    *image = NULL;
    *size = 0;
    *what = "file";
    *stage = "creating it in memory failed";
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl < 0 || H5Pset_fapl_core(fapl, n * BYTES_PER_PARTICLE + METADATA_BYTES, 0) < 0) {
        if (fapl >= 0) H5Pclose(fapl);
        h5_reason(reason);
        return -1;
    }
    hid_t f = H5Fcreate(name, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (f < 0) {
        h5_reason(reason);
        return -1;
    }
    const int64_t version = BFB_PARTICLES_H5_FORMAT_VERSION;
    int ok = 1;
    *stage = "write failed";
    if (write_root_attr(f, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time) < 0)
        ok = 0, *what = "attribute 'time'";
    else if (write_root_attr(f, "format_version", H5T_STD_I64LE, H5T_NATIVE_INT64, &version) < 0)
        ok = 0, *what = "attribute 'format_version'";
    for (int k = 0; k < N_FIELDS && ok; ++k)
        if (write_dataset(f, &FIELDS[k], n, data[k], k == CELL_FIELD ? -1 : 0, stage) < 0) {
            snprintf(dname, 64, "dataset '%s'", FIELDS[k].name);
            *what = dname;
            ok = 0;
        }
    if (ok) {
        *what = "file";
        *stage = "taking its image failed";
        /* Flushed first: HDF5 1.10.8's H5Fget_file_image alone returned an
         * image whose object headers were stale (unreadable, "bad object
         * header version number"; found by test_particlesH5). */
        ssize_t len = H5Fflush(f, H5F_SCOPE_GLOBAL) < 0 ? -1 : H5Fget_file_image(f, NULL, 0);
        *image = len > 0 ? malloc((size_t)len) : NULL;
        ok = *image && H5Fget_file_image(f, *image, (size_t)len) == len;
        if (ok) *size = (size_t)len;
    }
    if (!ok) h5_reason(reason);
    if (H5Fclose(f) < 0 && ok) {
        *what = "file";
        *stage = "close failed";
        h5_reason(reason);
        ok = 0;
    }
    if (!ok) {
        free(*image);
        *image = NULL;
    }
    return ok ? 0 : -1;
}

/* Writes the image to `tmp` and fsyncs it, so that the rename cannot reach
 * the disk before the data after a power cut.  Returns 0, or -1 with errno
 * and *stage set. */
static int write_file(const char *tmp, const void *image, size_t size, const char **stage)
{
    *stage = "cannot create it";
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) return -1;
    const char *p = image;
    int r = 0;
    *stage = "write failed";
    while (size > 0) {
        ssize_t w = write(fd, p, size);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            if (w == 0) errno = EIO;
            r = -1;
            break;
        }
        p += w;
        size -= (size_t)w;
    }
    if (r == 0 && fsync(fd) != 0) *stage = "fsync failed", r = -1;
    int e = errno;
    if (close(fd) != 0 && r == 0) *stage = "close failed", r = -1, e = errno;
    errno = e;
    return r;
}

/* Folder and temporary name of `path`: ".<base>.tmp.<pid>" beside the target,
 * so that rename() stays within one file system (atomic) and the hidden name is
 * not mistaken for output.  The folder must exist (the writers create none).
 * Returns 0 with *dir and *tmp allocated, or a bfb_status with errmsg set. */
int bfb_particles_target_names(const char *writer, const char *path, char **dir_out, char **tmp_out,
                        char *errmsg, size_t errlen)
{
    *dir_out = *tmp_out = NULL;
    const char *slash = strrchr(path, '/');
    size_t dlen = slash ? (size_t)(slash - path) : 0;
    const char *base = slash ? slash + 1 : path;
    if (!base[0]) {
        set_msg(errmsg, errlen, "%s: %s: names a folder, not a file", writer, path);
        return BFB_EINVAL;
    }
    size_t cap = strlen(path) + 64;
    char *dir = malloc(cap), *tmp = malloc(cap);
    if (!dir || !tmp) {
        free(dir);
        free(tmp);
        set_msg(errmsg, errlen, "%s: %s: out of memory", writer, path);
        return BFB_EIO;
    }
    if (slash)
        snprintf(dir, cap, "%.*s", (int)(dlen ? dlen : 1), dlen ? path : "/");
    else
        snprintf(dir, cap, ".");
    snprintf(tmp, cap, "%.*s.%s.tmp.%ld", (int)(slash ? dlen + 1 : 0), path, base, (long)getpid());
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        set_msg(errmsg, errlen,
                "%s: %s: folder '%s' does not exist (the writer creates no "
                "folders: write the time directory first)",
                writer, path, dir);
        free(dir);
        free(tmp);
        return BFB_EIO;
    }
    *dir_out = dir;
    *tmp_out = tmp;
    return BFB_OK;
}

/* The image to `tmp`, fsync, rename over `path`, fsync of the folder: a reader
 * sees the old file or the new one.  Returns BFB_OK or BFB_EIO with errmsg set;
 * the temporary file never stays behind a failure it can be removed after. */
int bfb_particles_publish(const char *writer, const char *path, const char *dir, const char *tmp,
                   const void *image, size_t size, char *errmsg, size_t errlen)
{
    const char *stage = "";
    if (write_file(tmp, image, size, &stage) < 0) {
        set_msg(errmsg, errlen, "%s: %s: temporary file %s: %s: %s", writer, path, tmp, stage,
                strerror(errno));
        if (unlink(tmp) == 0 && errmsg && errlen > 0) {
            size_t used = strlen(errmsg);
            snprintf(errmsg + used, errlen - used, " (temporary file removed)");
        }
        return BFB_EIO;
    }
    if (rename(tmp, path) != 0) {
        set_msg(errmsg, errlen, "%s: %s: cannot rename %s to it: %s (temporary file ", writer, path, tmp,
                strerror(errno));
        if (errmsg && errlen > 0) {
            size_t used = strlen(errmsg);
            snprintf(errmsg + used, errlen - used, unlink(tmp) == 0 ? "removed)" : "left behind)");
        }
        return BFB_EIO;
    }
    /* The directory entry itself; best effort (some file systems refuse fsync
     * on a directory, and the data is already safe). */
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
    return BFB_OK;
}

int bfb_particles_h5_write(const char *path, double time, size_t n,
                           const bfb_particles_h5_fields *fields, char *errmsg, size_t errlen)
{
    static const bfb_particles_h5_fields none; /* fields == NULL: all zero-filled */
    static const char writer[] = "particles.h5 writer";
    const bfb_particles_h5_fields *fl = fields ? fields : &none;
    set_msg(errmsg, errlen, "%s", "");

    if (!path || !path[0]) {
        set_msg(errmsg, errlen, "particles.h5 writer: no file name given");
        return BFB_EINVAL;
    }
    if (!isfinite(time)) {
        set_msg(errmsg, errlen, "particles.h5 writer: %s: time %g s is not finite", path, time);
        return BFB_EINVAL;
    }
    /* 3 n doubles must be addressable and describable as an HDF5 extent. */
    if (n > (SIZE_MAX - METADATA_BYTES) / BYTES_PER_PARTICLE) {
        set_msg(errmsg, errlen, "particles.h5 writer: %s: %zu particles is too many", path, n);
        return BFB_EINVAL;
    }
    if (fl->cell)
        for (size_t i = 0; i < n; ++i)
            if (fl->cell[i] < -1) {
                set_msg(errmsg, errlen,
                        "particles.h5 writer: %s: dataset 'cell': particle %zu has cell %lld "
                        "(a cell index >= 0, or -1 outside the mesh)",
                        path, i, (long long)fl->cell[i]);
                return BFB_EINVAL;
            }
    char *dir = NULL, *tmp = NULL;
    int status = bfb_particles_target_names(writer, path, &dir, &tmp, errmsg, errlen);
    if (status != BFB_OK) return status;

    /* HDF5 prints its error stack to stderr by default; the caller gets the
     * reason in errmsg instead.  The handler is global state of the library,
     * so it is restored on every exit. */
    H5E_auto2_t old_func = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);

    char reason[256] = "", dname[64];
    const char *what = "", *stage = "";
    const void *data[N_FIELDS] = {fl->id, fl->position, fl->velocity, fl->diameter,
                                  fl->density, fl->temperature, fl->gas_fraction,
                                  fl->slip_velocity, fl->Re_p, fl->Nu_p, fl->q_gp,
                                  fl->q_pp, fl->q_pgp, fl->q_rad, fl->cell};
    void *image = NULL;
    size_t size = 0;
    if (build_image(tmp, time, n, data, &image, &size, &what, dname, &stage, reason) < 0) {
        set_msg(errmsg, errlen, "particles.h5 writer: %s: %s: %s: %s", path, what, stage, reason);
        status = BFB_EIO;
    } else {
        status = bfb_particles_publish(writer, path, dir, tmp, image, size, errmsg, errlen);
    }
    free(image);
    H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
    free(dir);
    free(tmp);
    return status;
}

int bfb_particles_h5_info(const char *path, double *time, size_t *n, char *errmsg, size_t errlen)
{
    set_msg(errmsg, errlen, "%s", "");
    H5E_auto2_t old_func = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const char *what = "cannot open it as HDF5";
    hid_t f = path && path[0] ? H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
    hid_t a = -1, ds = -1, sp = -1;
    int ok = f >= 0;
    if (ok) {
        what = "no attribute 'time'";
        a = H5Aopen(f, "time", H5P_DEFAULT);
        ok = a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, time) >= 0;
    }
    if (ok) {
        what = "no dataset 'id' of one dimension";
        ds = H5Dopen2(f, "id", H5P_DEFAULT);
        sp = ds >= 0 ? H5Dget_space(ds) : -1;
        hsize_t dims[1] = {0};
        ok = sp >= 0 && H5Sget_simple_extent_ndims(sp) == 1 && H5Sget_simple_extent_dims(sp, dims, NULL) == 1;
        if (ok) *n = (size_t)dims[0];
    }
    char reason[256] = "";
    if (!ok) h5_reason(reason);
    if (sp >= 0) H5Sclose(sp);
    if (ds >= 0) H5Dclose(ds);
    if (a >= 0) H5Aclose(a);
    if (f >= 0) H5Fclose(f);
    H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
    if (!ok) {
        set_msg(errmsg, errlen, "particles.h5 reader: %s: %s (%s)", path ? path : "(null)", what, reason);
        return BFB_EIO;
    }
    return BFB_OK;
}

