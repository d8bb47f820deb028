/* bfbParticlesXdmf: the XDMF description of a case's particles for ParaView
 * (bfbParticlesXdmf.h).
 *
 *   bfbParticlesXdmf [-case DIR]
 *
 * Writes DIR/particles.xdmf, a temporal collection over every time directory that
 * holds a particles.h5.  The coupled solver keeps that file up to date itself; this
 * serves any case (copied time folders, older runs).  Exit status 0; 1 if a file
 * could not be read or written; 2: usage, or no particles.h5 in the case. */
#include "bfbKernels.h"
#include "bfbParticlesXdmf.h"

#include <stdio.h>
#include <string.h>

static int usage(const char *why)
{
    fprintf(stderr, "bfbParticlesXdmf: %s\nusage: bfbParticlesXdmf [-case DIR]\n", why);
    return 2;
}

int main(int argc, char **argv)
{
    const char *case_dir = ".";
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "-case")) {
            if (i + 1 >= argc) return usage("option -case needs a value");
            case_dir = argv[++i];
        } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "-help")) {
            usage("the XDMF description of a case's particles.h5 files, for ParaView");
            return 0;
        } else {
            char why[512];
            snprintf(why, sizeof why, "unknown option '%.400s'; allowed: -case", argv[i]);
            return usage(why);
        }
    }
    char message[1024];
    size_t times = 0, last_n = 0;
    const int status = bfb_particles_xdmf_write_case(case_dir, &times, &last_n, message, sizeof message);
    if (status != BFB_OK) {
        fprintf(stderr, "bfbParticlesXdmf: %s\n", message);
        return status == BFB_ENOTFOUND ? 2 : 1;
    }
    printf("bfbParticlesXdmf: wrote %s/%s: %zu time(s), %zu particles at the last\n", case_dir,
           BFB_PARTICLES_XDMF_FILE_NAME, times, last_n);
    return 0;
}
