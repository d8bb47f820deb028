/* test_particlesH5.c -- particles.h5 written by bfb_particles_h5_write and read
 * back with the HDF5 C API: every dataset's type, shape, units and values, the
 * root attributes, N = 0, NULL fields, and the failure paths (missing folder,
 * target that cannot be replaced, a write that fails half-way through, a bad
 * cell value) leave a message naming the file (and the dataset) and no
 * temporary file. */
#define _POSIX_C_SOURCE 200809L
#include "bfbParticlesH5.h"
#include "bfbTestAssert.h"

#include <hdf5.h>

#include <dirent.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *NAMES[15] = {"id", "position", "velocity", "diameter", "density",
                                "temperature", "gas_fraction", "slip_velocity", "Re_p",
                                "Nu_p", "q_gp", "q_pp", "q_pgp", "q_rad", "cell"};
static const char *UNITS[15] = {"1", "m", "m/s", "m", "kg/m3", "K", "1", "m/s",
                                "1", "1", "W", "W", "W", "W", "1"};

static char dir[64];

/* Entries of `dir` other than . and .. ; *tmp_found set if a temporary file is there. */
static int count_entries(int *tmp_found)
{
    DIR *d = opendir(dir);
    int n = 0;
    *tmp_found = 0;
    if (!d) return -1;
    for (struct dirent *e; (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (strstr(e->d_name, ".tmp.")) *tmp_found = 1;
        ++n;
    }
    closedir(d);
    return n;
}

static void check_units(hid_t ds, const char *expected)
{
    CHECK(H5Aexists(ds, "units") > 0);
    hid_t a = H5Aopen(ds, "units", H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    hid_t sp = H5Aget_space(a);
    /* a scalar variable-length UTF-8 string, as h5py writes one */
    CHECK(H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0);
    CHECK(H5Tget_cset(t) == H5T_CSET_UTF8);
    CHECK(H5Sget_simple_extent_type(sp) == H5S_SCALAR);
    char *value = NULL;
    hid_t mt = H5Tcopy(H5T_C_S1); /* HDF5 converts no string between character sets */
    H5Tset_size(mt, H5T_VARIABLE);
    H5Tset_cset(mt, H5T_CSET_UTF8);
    CHECK(H5Aread(a, mt, &value) >= 0 && value && strcmp(value, expected) == 0);
    if (value && strcmp(value, expected)) fprintf(stderr, "  units '%s', expected '%s'\n", value, expected);
    H5free_memory(value);
    H5Tclose(mt);
    H5Sclose(sp);
    H5Tclose(t);
    H5Aclose(a);
}

/* Reads the whole file and compares it with the record (data[k] NULL: the
 * fill value, 0 or -1 for cell). */
static void check_file(const char *path, double time, size_t n, const void *const data[15])
{
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    CHECK(f >= 0);
    if (f < 0) return;
    /* exactly the two root attributes and the 15 datasets */
    H5O_info_t oi;
    CHECK(H5Oget_info(f, &oi) >= 0 && oi.num_attrs == 2);
    H5G_info_t gi;
    CHECK(H5Gget_info(f, &gi) >= 0 && gi.nlinks == 15);

    double t = -1;
    hid_t a = H5Aopen(f, "time", H5P_DEFAULT);
    hid_t at = H5Aget_type(a);
    CHECK(H5Tget_class(at) == H5T_FLOAT && H5Tget_size(at) == 8);
    CHECK(H5Aread(a, H5T_NATIVE_DOUBLE, &t) >= 0 && t == time);
    H5Tclose(at);
    H5Aclose(a);
    long long v = -1;
    a = H5Aopen(f, "format_version", H5P_DEFAULT);
    at = H5Aget_type(a);
    CHECK(H5Tget_class(at) == H5T_INTEGER && H5Tget_size(at) == 8 && H5Tget_sign(at) == H5T_SGN_2);
    CHECK(H5Aread(a, H5T_NATIVE_LLONG, &v) >= 0 && v == 1);
    H5Tclose(at);
    H5Aclose(a);

    double *dbuf = malloc(sizeof(double) * (3 * n + 1));
    int64_t *ibuf = malloc(sizeof(int64_t) * (n + 1));
    for (int k = 0; k < 15; ++k) {
        int is_int = k == 0 || k == 14, cols = (k == 1 || k == 2) ? 3 : 1;
        hid_t ds = H5Dopen2(f, NAMES[k], H5P_DEFAULT);
        CHECK(ds >= 0);
        if (ds < 0) { fprintf(stderr, "  dataset %s missing\n", NAMES[k]); continue; }
        hid_t ty = H5Dget_type(ds);
        CHECK(H5Tget_class(ty) == (is_int ? H5T_INTEGER : H5T_FLOAT));
        CHECK(H5Tget_size(ty) == 8);
        CHECK(H5Tget_order(ty) == H5T_ORDER_LE);
        if (is_int) CHECK(H5Tget_sign(ty) == H5T_SGN_2);
        H5Tclose(ty);
        hid_t sp = H5Dget_space(ds);
        hsize_t dims[2] = {99, 99};
        int rank = H5Sget_simple_extent_dims(sp, dims, NULL);
        CHECK(rank == (cols == 3 ? 2 : 1));
        CHECK(dims[0] == n);
        if (cols == 3) CHECK(dims[1] == 3);
        H5Sclose(sp);
        check_units(ds, UNITS[k]);
        size_t m = n * (size_t)cols;
        if (n > 0) {
            int same = 1;
            if (is_int) {
                CHECK(H5Dread(ds, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ibuf) >= 0);
                const int64_t *ref = data[k];
                for (size_t i = 0; i < m; ++i)
                    same &= ibuf[i] == (ref ? ref[i] : (k == 14 ? -1 : 0));
            } else {
                CHECK(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, dbuf) >= 0);
                const double *ref = data[k];
                for (size_t i = 0; i < m; ++i) same &= dbuf[i] == (ref ? ref[i] : 0.0);
            }
            CHECK(same);
            if (!same) fprintf(stderr, "  dataset %s: values differ\n", NAMES[k]);
        }
        H5Dclose(ds);
    }
    free(dbuf);
    free(ibuf);
    CHECK(H5Fclose(f) >= 0);
}

/* A record of n particles with distinct values in every field. */
typedef struct {
    int64_t id[8], cell[8];
    double x[24], v[24], s[12][8];
} record;

static void make_record(record *r, size_t n, bfb_particles_h5_fields *fl, const void *data[15])
{
    for (size_t i = 0; i < n; ++i) {
        r->id[i] = 1000 + (int64_t)i;
        r->cell[i] = (i == 2) ? -1 : (int64_t)(7 * i); /* particle 2 outside the mesh */
        for (int c = 0; c < 3; ++c) {
            r->x[3 * i + c] = 1e-3 * (double)(i + 1) + 1e-5 * c;
            r->v[3 * i + c] = -0.01 * (double)i + 0.001 * c;
        }
        for (int k = 0; k < 12; ++k) r->s[k][i] = (k + 1) * 10.0 + 0.125 * (double)i;
    }
    memset(fl, 0, sizeof *fl);
    fl->id = r->id;
    fl->position = r->x;
    fl->velocity = r->v;
    fl->diameter = r->s[0];
    fl->density = r->s[1];
    fl->temperature = r->s[2];
    fl->gas_fraction = r->s[3];
    fl->slip_velocity = r->s[4];
    fl->Re_p = r->s[5];
    fl->Nu_p = r->s[6];
    fl->q_gp = r->s[7];
    fl->q_pp = r->s[8];
    fl->q_pgp = r->s[9];
    fl->q_rad = r->s[10];
    fl->cell = r->cell;
    const void *d[15] = {fl->id, fl->position, fl->velocity, fl->diameter, fl->density,
                         fl->temperature, fl->gas_fraction, fl->slip_velocity, fl->Re_p,
                         fl->Nu_p, fl->q_gp, fl->q_pp, fl->q_pgp, fl->q_rad, fl->cell};
    memcpy(data, d, sizeof d);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/bfb_particlesH5_XXXXXX");
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 1; }
    char path[128], msg[1024];
    snprintf(path, sizeof path, "%s/particles.h5", dir);
    int tmp_found;

    /* the HDF5 error printer of the caller is left as it was */
    H5E_auto2_t f0, f1;
    void *d0, *d1;
    H5Eget_auto2(H5E_DEFAULT, &f0, &d0);

    /* 1. a full record */
    record r;
    bfb_particles_h5_fields fl;
    const void *data[15];
    make_record(&r, 5, &fl, data);
    int rc = bfb_particles_h5_write(path, 0.125, 5, &fl, msg, sizeof msg);
    CHECK(rc == BFB_OK && msg[0] == '\0');
    check_file(path, 0.125, 5, data);
    CHECK(count_entries(&tmp_found) == 1 && !tmp_found);
    H5Eget_auto2(H5E_DEFAULT, &f1, &d1);
    CHECK(f1 == f0 && d1 == d0);

    /* 2. N = 0: empty datasets, same layout; replaces the previous file */
    const void *none[15] = {0};
    CHECK(bfb_particles_h5_write(path, 0.25, 0, &fl, msg, sizeof msg) == BFB_OK);
    check_file(path, 0.25, 0, none);
    CHECK(bfb_particles_h5_write(path, 0.25, 0, NULL, msg, sizeof msg) == BFB_OK);
    check_file(path, 0.25, 0, none);

    /* 3. NULL fields: zeros, cell -1; a relative path works too */
    bfb_particles_h5_fields part = {0};
    part.id = r.id;
    part.Re_p = r.s[5];
    const void *pdata[15] = {r.id, 0, 0, 0, 0, 0, 0, 0, r.s[5], 0, 0, 0, 0, 0, 0};
    CHECK(bfb_particles_h5_write(path, 1.5, 4, &part, msg, sizeof msg) == BFB_OK);
    check_file(path, 1.5, 4, pdata);
    char cwd[512];
    if (getcwd(cwd, sizeof cwd) && chdir(dir) == 0) {
        CHECK(bfb_particles_h5_write("particles.h5", 2.0, 5, &fl, msg, sizeof msg) == BFB_OK);
        check_file("particles.h5", 2.0, 5, data);
        CHECK(chdir(cwd) == 0);
    }
    CHECK(count_entries(&tmp_found) == 1 && !tmp_found);

    /* 4. invalid input: nothing written, the old file is untouched */
    int64_t badcell[5] = {0, 1, -2, 3, 4};
    bfb_particles_h5_fields bad = fl;
    bad.cell = badcell;
    rc = bfb_particles_h5_write(path, 3.0, 5, &bad, msg, sizeof msg);
    CHECK(rc == BFB_EINVAL && strstr(msg, path) && strstr(msg, "dataset 'cell'") &&
          strstr(msg, "particle 2 has cell -2"));
    printf("bad cell: %s\n", msg);
    CHECK(bfb_particles_h5_write(path, NAN, 5, &fl, msg, sizeof msg) == BFB_EINVAL &&
          strstr(msg, "not finite"));
    CHECK(bfb_particles_h5_write(NULL, 1.0, 5, &fl, msg, sizeof msg) == BFB_EINVAL);
    CHECK(bfb_particles_h5_write("", 1.0, 5, &fl, msg, sizeof msg) == BFB_EINVAL);
    check_file(path, 2.0, 5, data);

    /* 5. missing folder: no folder is created, the message says so */
    char missing[160];
    snprintf(missing, sizeof missing, "%s/0.3/particles.h5", dir);
    rc = bfb_particles_h5_write(missing, 0.3, 5, &fl, msg, sizeof msg);
    CHECK(rc == BFB_EIO && strstr(msg, missing) && strstr(msg, "does not exist"));
    printf("missing folder: %s\n", msg);
    struct stat st;
    snprintf(missing, sizeof missing, "%s/0.3", dir);
    CHECK(stat(missing, &st) != 0);

    /* 6. the target cannot be replaced (it is a folder): the rename fails
     * after the whole temporary file was written; it is removed */
    char blocked[160];
    snprintf(blocked, sizeof blocked, "%s/blocked.h5", dir);
    CHECK(mkdir(blocked, 0755) == 0);
    rc = bfb_particles_h5_write(blocked, 0.5, 5, &fl, msg, sizeof msg);
    CHECK(rc == BFB_EIO && strstr(msg, blocked) && strstr(msg, "cannot rename") &&
          strstr(msg, "removed"));
    printf("target is a folder: %s\n", msg);
    CHECK(count_entries(&tmp_found) == 2 && !tmp_found);
    rmdir(blocked);

    /* 7. a write failing half-way (file size limit, as a full disk would):
     * the reason is given, the temporary file is removed and the
     * previous particles.h5 is still the complete old one */
    {
        enum { NBIG = 100000 };
        int64_t *ids = calloc(NBIG, sizeof *ids);
        struct rlimit old, lim;
        getrlimit(RLIMIT_FSIZE, &old);
        lim = old;
        lim.rlim_cur = 64 * 1024;
        void (*oldsig)(int) = signal(SIGXFSZ, SIG_IGN); /* EFBIG instead of a kill */
        bfb_particles_h5_fields big = {0};
        big.id = ids;
        CHECK(ids && setrlimit(RLIMIT_FSIZE, &lim) == 0);
        rc = bfb_particles_h5_write(path, 9.0, NBIG, &big, msg, sizeof msg);
        setrlimit(RLIMIT_FSIZE, &old);
        signal(SIGXFSZ, oldsig);
        CHECK(rc == BFB_EIO && strstr(msg, path) && strstr(msg, "write failed") &&
              strstr(msg, "File too large") && strstr(msg, "removed"));
        printf("write fails half-way: %s\n", msg);
        CHECK(count_entries(&tmp_found) == 1 && !tmp_found);
        check_file(path, 2.0, 5, data);
        free(ids);
    }
    H5Eget_auto2(H5E_DEFAULT, &f1, &d1);
    CHECK(f1 == f0 && d1 == d0);

    /* a status string for the new code */
    CHECK(strcmp(bfb_status_string(BFB_EIO), "file input/output failed") == 0);

    unlink(path);
    rmdir(dir);
    return bfb_test_report("test_particlesH5");
}
