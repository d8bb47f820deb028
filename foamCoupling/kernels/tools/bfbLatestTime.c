/* bfbLatestTime: the time a coupled case restarts from (bfbWriteTimes.h).
 *
 *   bfbLatestTime [-case DIR] [-quarantine] [-check TIME]
 *
 * Prints the latest complete write time of the case (else its first time) on standard
 * output and one line per time looked at on standard error.  -quarantine moves the later
 * incomplete times to DIR/incompleteTimes/, as the solver does at a latestTime start;
 * -check TIME only says whether TIME is complete (exit status 0 if it is, 1 if not).
 * Exit status 2: usage or no time directory; 3: a move failed. */
#include "bfbKernels.h"
#include "bfbWriteTimes.h"

#include <stdio.h>
#include <string.h>

static int usage(const char *why)
{
    fprintf(stderr, "bfbLatestTime: %s\nusage: bfbLatestTime [-case DIR] [-quarantine] [-check TIME]\n",
            why);
    return 2;
}

int main(int argc, char **argv)
{
    const char *case_dir = ".", *check = NULL;
    int quarantine = 0;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "-case") || !strcmp(argv[i], "-check")) {
            if (i + 1 >= argc) return usage("option needs a value");
            if (!strcmp(argv[i], "-case")) case_dir = argv[++i];
            else check = argv[++i];
        } else if (!strcmp(argv[i], "-quarantine")) {
            quarantine = 1;
        } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "-help")) {
            usage("the time a coupled case restarts from");
            return 0;
        } else {
            char why[512];
            snprintf(why, sizeof why, "unknown option '%.400s'; allowed: -case -quarantine -check", argv[i]);
            return usage(why);
        }
    }
    if (check) {
        char why[2048];
        const int ok = bfb_write_times_check(case_dir, check, why, sizeof why) == BFB_OK;
        fprintf(ok ? stdout : stderr, "%s: %s\n", check, why);
        return ok ? 0 : 1;
    }
    char time[256], report[65536];
    int initial = 0;
    const int status = bfb_write_times_latest(case_dir, quarantine, time, sizeof time, &initial,
                                              report, sizeof report);
    fputs(report, stderr);
    if (status == BFB_ENOTFOUND) return 2;
    printf("%s\n", time);
    return status == BFB_OK ? 0 : 3;
}
