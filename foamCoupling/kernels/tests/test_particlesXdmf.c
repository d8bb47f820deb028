/* test_particlesXdmf.c -- the XDMF description of particles.h5 files
 * (bfbParticlesXdmf.h): one grid per time in time order, every dataset of the
 * format referenced with its shape and type, XML escaping, a time without
 * particles, the case scan (time folders only, sorted by the files' times), and the
 * named errors.  ParaView's read-back is tests/foam/particlesXdmf.py. */
#define _POSIX_C_SOURCE 200809L
#include "bfbParticlesH5.h"
#include "bfbParticlesXdmf.h"
#include "bfbTestAssert.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) n = 0;
    if (s) s[n] = '\0';
    fclose(f);
    return s;
}

static int count(const char *text, const char *what)
{
    int k = 0;
    for (const char *p = text; (p = strstr(p, what)) != NULL; p += strlen(what)) ++k;
    return k;
}

static void write_h5(const char *dir, const char *time_name, double time, size_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, time_name);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/%s/particles.h5", dir, time_name);
    char msg[512];
    CHECK(bfb_particles_h5_write(path, time, n, NULL, msg, sizeof msg) == BFB_OK);
}

int main(void)
{
    char dir[] = "bfb_xdmf_test_XXXXXX"; /* in the working folder (ctest: the build tree) */
    CHECK(mkdtemp(dir) != NULL);
    char msg[1024], path[512];
    size_t times = 0, last = 0;

    /* no particles.h5 yet: ENOTFOUND, nothing written */
    CHECK(bfb_particles_xdmf_write_case(dir, &times, &last, msg, sizeof msg) == BFB_ENOTFOUND);
    CHECK(strstr(msg, "no time directory holds a particles.h5") != NULL);
    snprintf(path, sizeof path, "%s/particles.xdmf", dir);
    CHECK(access(path, F_OK) != 0);

    /* times out of lexical order, one empty, and folders that are not times */
    write_h5(dir, "0.5", 0.5, 7);
    write_h5(dir, "0.05", 0.05, 3);
    write_h5(dir, "1e-06", 1e-6, 0);
    write_h5(dir, "constant", 9.0, 5); /* not a time folder: ignored */
    CHECK(bfb_particles_xdmf_write_case(dir, &times, &last, msg, sizeof msg) == BFB_OK);
    CHECK(times == 3 && last == 7);
    char *x = slurp(path);
    CHECK(x != NULL);
    if (x) {
        CHECK(count(x, "GridType=\"Collection\" CollectionType=\"Temporal\"") == 1);
        CHECK(count(x, "GridType=\"Uniform\"") == 3);
        const char *a = strstr(x, "<Time Value=\"9.9999999999999995e-07\"/>");
        const char *b = strstr(x, "<Time Value=\"0.050000000000000003\"/>");
        const char *c = strstr(x, "<Time Value=\"0.5\"/>");
        CHECK(a && b && c && a < b && b < c); /* sorted by time, %.17g round-trips */
        CHECK(strstr(x, "constant/") == NULL);
        CHECK(strstr(x, "<DataItem Dimensions=\"3 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                        "0.05/particles.h5:/position</DataItem>") != NULL);
        CHECK(strstr(x, "<DataItem Dimensions=\"7\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
                        "0.5/particles.h5:/cell</DataItem>") != NULL);
        CHECK(strstr(x, "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">") != NULL);
        /* 14 point-data datasets per non-empty time, none for the empty one */
        CHECK(count(x, "<Attribute ") == 2 * 14);
        CHECK(count(x, "Format=\"HDF\"") == 2 * 15);
        CHECK(count(x, "NumberOfElements=\"0\"") == 1);
        CHECK(strstr(x, "1e-06/particles.h5") == NULL);
        free(x);
    }

    /* one entry, a name that needs escaping */
    bfb_particles_xdmf_entry e = {0.25, "a&b<c>/\"p\".h5", 2};
    snprintf(path, sizeof path, "%s/one.xdmf", dir);
    CHECK(bfb_particles_xdmf_write(path, &e, 1, msg, sizeof msg) == BFB_OK);
    x = slurp(path);
    if (x) {
        CHECK(strstr(x, "a&amp;b&lt;c&gt;/&quot;p&quot;.h5:/id") != NULL);
        CHECK(strstr(x, "Collection") == NULL && count(x, "<Grid ") == 1);
        free(x);
    }

    /* named errors */
    CHECK(bfb_particles_xdmf_write("", &e, 1, msg, sizeof msg) == BFB_EINVAL);
    CHECK(bfb_particles_xdmf_write(path, &e, 0, msg, sizeof msg) == BFB_EINVAL);
    bfb_particles_xdmf_entry bad = {1.0 / 0.0, "x.h5", 1};
    CHECK(bfb_particles_xdmf_write(path, &bad, 1, msg, sizeof msg) == BFB_EINVAL);
    CHECK(strstr(msg, "entry 0: time is not finite") != NULL);
    bad.time = 0.0;
    bad.h5_path = "";
    CHECK(bfb_particles_xdmf_write(path, &bad, 1, msg, sizeof msg) == BFB_EINVAL);
    snprintf(path, sizeof path, "%s/missing/one.xdmf", dir);
    CHECK(bfb_particles_xdmf_write(path, &e, 1, msg, sizeof msg) == BFB_EIO);
    CHECK(strstr(msg, "does not exist") != NULL);
    CHECK(bfb_particles_xdmf_write_case("/nonexistent/case", NULL, NULL, msg, sizeof msg) == BFB_EIO);
    CHECK(strstr(msg, "cannot open the case folder '/nonexistent/case'") != NULL);

    /* bfb_particles_h5_info */
    double t = -1;
    size_t n = 99;
    snprintf(path, sizeof path, "%s/0.5/particles.h5", dir);
    CHECK(bfb_particles_h5_info(path, &t, &n, msg, sizeof msg) == BFB_OK && t == 0.5 && n == 7);
    snprintf(path, sizeof path, "%s/0.5/nothing.h5", dir);
    CHECK(bfb_particles_h5_info(path, &t, &n, msg, sizeof msg) == BFB_EIO);
    CHECK(strstr(msg, "nothing.h5: cannot open it as HDF5") != NULL);

    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
    return bfb_test_report("test_particlesXdmf");
}
