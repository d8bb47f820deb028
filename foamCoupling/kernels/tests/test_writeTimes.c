/* bfbWriteTimes: the latest complete write time of constructed cases.  A time counts
 * only with its marker, the ranks it names and a DEM restart of the recorded size that
 * passes the format check; later incomplete times are reported and, on request, moved
 * out of the way; a case without a complete write time restarts from its first time. */
#define _POSIX_C_SOURCE 200809L
#include "bfbKernels.h"
#include "bfbTestAssert.h"
#include "bfbWriteTimes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char root[256];

static void make_dir(const char *rel)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", root, rel);
    mkdir(p, 0777);
}

static void write_file(const char *rel, const char *text)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", root, rel);
    FILE *f = fopen(p, "w");
    fputs(text, f);
    fclose(f);
}

static int exists(const char *rel)
{
    char p[512];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", root, rel);
    return stat(p, &st) == 0;
}

int main(void)
{
    char msg[4096], time[64], report[8192];
    int initial = -1;
    /* in the test's working directory (ctest: the build tree) */
    snprintf(root, sizeof root, "bfb_writeTimes_%ld", (long)getpid());
    mkdir(root, 0777);
    make_dir("0");
    make_dir("DEM");
    make_dir("constant");

    /* only the initial time: it is where the case starts */
    CHECK(bfb_write_times_latest(root, 0, time, sizeof time, &initial, report, sizeof report) == BFB_OK);
    CHECK(!strcmp(time, "0") && initial == 1);

    /* 0.01 complete without DEM restart (a gas-only case) */
    make_dir("0.01");
    CHECK(bfb_write_times_mark(root, "0.01", 1, "", msg, sizeof msg) == BFB_OK);
    CHECK(bfb_write_times_check(root, "0.01", msg, sizeof msg) == BFB_OK);
    /* 0.02: the run was killed while writing it (fields, no marker) */
    make_dir("0.02");
    write_file("0.02/U", "partial");
    CHECK(bfb_write_times_check(root, "0.02", msg, sizeof msg) == BFB_ENOTFOUND);
    CHECK(strstr(msg, "bfbWriteComplete") != NULL);
    CHECK(bfb_write_times_latest(root, 0, time, sizeof time, &initial, report, sizeof report) == BFB_OK);
    CHECK(!strcmp(time, "0.01") && initial == 0);
    CHECK(strstr(report, "0.02: skipped") != NULL && strstr(report, "0.01: complete") != NULL);

    /* a marker whose DEM restart is missing, then of another size, then not a restart */
    make_dir("0.03");
    CHECK(bfb_write_times_mark(root, "0.03", 1, "DEM/restart.0.03", msg, sizeof msg) == BFB_EINVAL);
    write_file("DEM/restart.0.03", "0123456789");
    CHECK(bfb_write_times_mark(root, "0.03", 1, "DEM/restart.0.03", msg, sizeof msg) == BFB_OK);
    write_file("DEM/restart.0.03", "01234");
    CHECK(bfb_write_times_check(root, "0.03", msg, sizeof msg) == BFB_ENOTFOUND);
    CHECK(strstr(msg, "DEM/restart.0.03") != NULL);
    write_file("DEM/restart.0.03", "0123456789");
    CHECK(bfb_write_times_check(root, "0.03", msg, sizeof msg) == BFB_ENOTFOUND);
    CHECK(strstr(msg, "not a restart file") != NULL);

    /* a marker naming two ranks, one processor directory missing */
    make_dir("0.04");
    make_dir("processor0");
    make_dir("processor1");
    make_dir("processor0/0.04");
    CHECK(bfb_write_times_mark(root, "0.04", 2, "", msg, sizeof msg) == BFB_OK);
    CHECK(bfb_write_times_check(root, "0.04", msg, sizeof msg) == BFB_ENOTFOUND);
    CHECK(strstr(msg, "processor1/0.04") != NULL);
    make_dir("processor1/0.04");
    CHECK(bfb_write_times_check(root, "0.04", msg, sizeof msg) == BFB_OK);
    /* removing the marker before a rewrite makes the time incomplete again */
    CHECK(bfb_write_times_unmark(root, "0.04", msg, sizeof msg) == BFB_OK);
    CHECK(bfb_write_times_unmark(root, "0.04", msg, sizeof msg) == BFB_OK);
    CHECK(bfb_write_times_check(root, "0.04", msg, sizeof msg) == BFB_ENOTFOUND);

    /* a time only in processor0 (root directory never written) is seen too */
    make_dir("processor0/0.05");
    /* quarantine: 0.05, 0.04, 0.03 and 0.02 move out, 0.01 is chosen */
    CHECK(bfb_write_times_latest(root, 1, time, sizeof time, &initial, report, sizeof report) == BFB_OK);
    CHECK(!strcmp(time, "0.01") && initial == 0);
    CHECK(!exists("0.02") && !exists("0.03") && !exists("0.04") && !exists("processor0/0.04"));
    CHECK(!exists("processor1/0.04") && !exists("processor0/0.05") && !exists("DEM/restart.0.03"));
    CHECK(exists("incompleteTimes/0.04/root") && exists("incompleteTimes/0.04/processor1"));
    CHECK(exists("incompleteTimes/0.03/restart.0.03") && exists("incompleteTimes/0.02/root/U"));
    CHECK(exists("0.01") && exists("0"));
    CHECK(strstr(report, "moved to") != NULL);
    /* a second quarantine of the same time name does not overwrite the first */
    make_dir("0.02");
    CHECK(bfb_write_times_latest(root, 1, time, sizeof time, &initial, report, sizeof report) == BFB_OK);
    CHECK(exists("incompleteTimes/0.02.1/root"));

    /* no time directory at all */
    char empty[300];
    snprintf(empty, sizeof empty, "%s/constant", root);
    CHECK(bfb_write_times_latest(empty, 0, time, sizeof time, &initial, report, sizeof report) == BFB_ENOTFOUND);

    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf %s", root);
    CHECK(system(cmd) == 0);
    return bfb_test_report("test_writeTimes");
}
