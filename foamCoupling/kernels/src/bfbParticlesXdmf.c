/* bfbParticlesXdmf.c -- XDMF descriptions of particles.h5 files
 * (bfbParticlesXdmf.h): XML that points into the HDF5 files, written crash-safe. */
#define _POSIX_C_SOURCE 200809L
#include "bfbParticlesXdmf.h"
#include "bfbParticlesFormat.h"
#include "bfbParticlesH5.h"

#include <dirent.h>
#include <math.h>
#include <stdarg.h> /* put() */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define FIELDS bfb_particles_fields
#define N_FIELDS BFB_PARTICLES_N_FIELDS
#define POSITION_FIELD BFB_PARTICLES_POSITION_FIELD
typedef bfb_particles_field_desc field_desc;

#define set_msg bfb_particles_message

typedef struct {
    char *buf;
    size_t len, cap;
    int failed;
} text_buf;

static void put(text_buf *t, const char *fmt, ...)
{
    if (t->failed) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(t->buf ? t->buf + t->len : NULL, t->buf ? t->cap - t->len : 0, fmt, ap);
        va_end(ap);
        if (k < 0) {
            t->failed = 1;
            return;
        }
        if (t->buf && t->len + (size_t)k < t->cap) {
            t->len += (size_t)k;
            return;
        }
        size_t cap = (t->cap ? 2 * t->cap : 4096) + (size_t)k;
        char *b = realloc(t->buf, cap);
        if (!b) {
            t->failed = 1;
            return;
        }
        t->buf = b;
        t->cap = cap;
    }
}

/* An XML attribute or text value: & < > " escaped. */
static void put_escaped(text_buf *t, const char *s)
{
    for (; *s; ++s) {
        switch (*s) {
        case '&': put(t, "&amp;"); break;
        case '<': put(t, "&lt;"); break;
        case '>': put(t, "&gt;"); break;
        case '"': put(t, "&quot;"); break;
        default: put(t, "%c", *s);
        }
    }
}

static void put_data_item(text_buf *t, const field_desc *d, size_t n, const char *h5, const char *indent)
{
    if (d->cols > 1)
        put(t, "%s<DataItem Dimensions=\"%zu %d\"", indent, n, d->cols);
    else
        put(t, "%s<DataItem Dimensions=\"%zu\"", indent, n);
    put(t, " NumberType=\"%s\" Precision=\"8\" Format=\"HDF\">", d->is_int ? "Int" : "Float");
    put_escaped(t, h5);
    put(t, ":/%s</DataItem>\n", d->name);
}

/* One grid: the points at 'position' and every other dataset as point data. */
static void put_grid(text_buf *t, const bfb_particles_xdmf_entry *e, const char *indent)
{
    put(t, "%s<Grid Name=\"particles\" GridType=\"Uniform\">\n", indent);
    put(t, "%s  <Time Value=\"%.17g\"/>\n", indent, e->time);
    put(t, "%s  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%zu\" NodesPerElement=\"1\"/>\n",
        indent, e->n);
    if (e->n == 0) {
        put(t, "%s  <Geometry GeometryType=\"XYZ\">\n", indent);
        put(t, "%s    <DataItem Dimensions=\"0 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
               "</DataItem>\n", indent);
        put(t, "%s  </Geometry>\n%s</Grid>\n", indent, indent);
        return;
    }
    char inner[64];
    snprintf(inner, sizeof inner, "%s    ", indent);
    put(t, "%s  <Geometry GeometryType=\"XYZ\">\n", indent);
    put_data_item(t, &FIELDS[POSITION_FIELD], e->n, e->h5_path, inner);
    put(t, "%s  </Geometry>\n", indent);
    for (int k = 0; k < N_FIELDS; ++k) {
        const field_desc *d = &FIELDS[k];
        if (k == POSITION_FIELD) continue;
        put(t, "%s  <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", indent, d->name,
            d->cols == 3 ? "Vector" : "Scalar");
        put_data_item(t, d, e->n, e->h5_path, inner);
        put(t, "%s  </Attribute>\n", indent);
    }
    put(t, "%s</Grid>\n", indent);
}

/* The document; collection 0 for a single grid (count 1). */
static int write_document(const char *path, const bfb_particles_xdmf_entry *entries, size_t count,
                          int collection, char *errmsg, size_t errlen)
{
    static const char writer[] = "particles.xdmf writer";
    text_buf t = {0};
    put(&t, "<?xml version=\"1.0\" ?>\n");
    put(&t, "<!-- The particles of particles.h5 (format_version %d) as points; written by BFBcoupling -->\n",
        BFB_PARTICLES_H5_FORMAT_VERSION);
    put(&t, "<Xdmf Version=\"2.0\">\n  <Domain>\n");
    if (!collection) {
        put_grid(&t, &entries[0], "    ");
    } else {
        put(&t, "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (size_t i = 0; i < count; ++i) put_grid(&t, &entries[i], "      ");
        put(&t, "    </Grid>\n");
    }
    put(&t, "  </Domain>\n</Xdmf>\n");
    if (t.failed) {
        free(t.buf);
        set_msg(errmsg, errlen, "%s: %s: out of memory", writer, path);
        return BFB_EIO;
    }
    char *dir = NULL, *tmp = NULL;
    int status = bfb_particles_target_names(writer, path, &dir, &tmp, errmsg, errlen);
    if (status == BFB_OK) status = bfb_particles_publish(writer, path, dir, tmp, t.buf, t.len, errmsg, errlen);
    free(t.buf);
    free(dir);
    free(tmp);
    return status;
}

int bfb_particles_xdmf_write(const char *path, const bfb_particles_xdmf_entry *entries, size_t count,
                             char *errmsg, size_t errlen)
{
    static const char writer[] = "particles.xdmf writer";
    set_msg(errmsg, errlen, "%s", "");
    if (!path || !path[0]) {
        set_msg(errmsg, errlen, "%s: no file name given", writer);
        return BFB_EINVAL;
    }
    if (!entries || count == 0) {
        set_msg(errmsg, errlen, "%s: %s: no particles.h5 file to describe", writer, path);
        return BFB_EINVAL;
    }
    for (size_t i = 0; i < count; ++i)
        if (!isfinite(entries[i].time) || !entries[i].h5_path || !entries[i].h5_path[0]) {
            set_msg(errmsg, errlen, "%s: %s: entry %zu: %s", writer, path, i,
                    isfinite(entries[i].time) ? "no particles.h5 path" : "time is not finite");
            return BFB_EINVAL;
        }
    return write_document(path, entries, count, count > 1, errmsg, errlen);
}

typedef struct {
    char name[256]; /* the time directory */
    char h5[300];   /* <name>/particles.h5 */
    double time;    /* s, the file's attribute */
    size_t n;
} time_entry;

static int by_time(const void *a, const void *b)
{
    const double x = ((const time_entry *)a)->time, y = ((const time_entry *)b)->time;
    return (x > y) - (x < y);
}

int bfb_particles_xdmf_write_case(const char *case_dir, size_t *times, size_t *last_n, char *errmsg,
                                  size_t errlen)
{
    static const char writer[] = "particles.xdmf writer";
    set_msg(errmsg, errlen, "%s", "");
    if (times) *times = 0;
    if (last_n) *last_n = 0;
    DIR *d = case_dir && case_dir[0] ? opendir(case_dir) : NULL;
    if (!d) {
        set_msg(errmsg, errlen, "%s: cannot open the case folder '%s'", writer, case_dir ? case_dir : "");
        return BFB_EIO;
    }
    time_entry *list = NULL;
    size_t count = 0, cap = 0;
    int status = BFB_OK;
    char path[4400];
    struct dirent *e;
    while (status == BFB_OK && (e = readdir(d)) != NULL) {
        /* A time directory's name is a number (OpenFOAM's timeName). */
        char *end = NULL;
        (void)strtod(e->d_name, &end);
        if (end == e->d_name || *end != '\0' || strlen(e->d_name) >= sizeof list->name) continue;
        snprintf(path, sizeof path, "%s/%s/%s", case_dir, e->d_name, BFB_PARTICLES_H5_FILE_NAME);
        struct stat st;
        if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
        if (count == cap) {
            cap = cap ? 2 * cap : 64;
            time_entry *grown = realloc(list, cap * sizeof *list);
            if (!grown) {
                set_msg(errmsg, errlen, "%s: %s: out of memory", writer, case_dir);
                status = BFB_EIO;
                break;
            }
            list = grown;
        }
        time_entry *t = &list[count];
        snprintf(t->name, sizeof t->name, "%s", e->d_name);
        snprintf(t->h5, sizeof t->h5, "%s/%s", e->d_name, BFB_PARTICLES_H5_FILE_NAME);
        if (bfb_particles_h5_info(path, &t->time, &t->n, errmsg, errlen) != BFB_OK) status = BFB_EIO;
        else ++count;
    }
    closedir(d);
    if (status == BFB_OK && count == 0) {
        set_msg(errmsg, errlen, "%s: %s: no time directory holds a %s", writer, case_dir,
                BFB_PARTICLES_H5_FILE_NAME);
        status = BFB_ENOTFOUND;
    }
    bfb_particles_xdmf_entry *entries = status == BFB_OK ? malloc(count * sizeof *entries) : NULL;
    if (status == BFB_OK && !entries) {
        set_msg(errmsg, errlen, "%s: %s: out of memory", writer, case_dir);
        status = BFB_EIO;
    }
    if (status == BFB_OK) {
        qsort(list, count, sizeof *list, by_time);
        for (size_t i = 0; i < count; ++i) {
            entries[i].time = list[i].time;
            entries[i].h5_path = list[i].h5;
            entries[i].n = list[i].n;
        }
        snprintf(path, sizeof path, "%s/%s", case_dir, BFB_PARTICLES_XDMF_FILE_NAME);
        /* One time is still a collection, so that readers see a time series
         * that grows as the run writes more. */
        status = write_document(path, entries, count, 1, errmsg, errlen);
        if (status == BFB_OK) {
            if (times) *times = count;
            if (last_n) *last_n = list[count - 1].n;
        }
    }
    free(entries);
    free(list);
    return status;
}
