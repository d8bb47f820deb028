/* fix nve/sphere/bfb's arguments (bfbFixArgs.h; syntax in styles/fix_nve_sphere_bfb.h). */
#include "bfbFixArgsShared.h"

#include <string.h>

bfb_args_status bfb_nve_sphere_args_parse(int narg, const char *const *arg, int dimension, bfb_nve_sphere_args *out,
                                          char *message, size_t size)
{
    const bfb_args_cursor c = {"fix nve/sphere/bfb", narg, arg, message, size};
    if (message && size) message[0] = '\0';
    memset(out, 0, sizeof *out);
    for (int i = 0; i < narg; i += 6) {
        if (strcmp(arg[i], "gravity")) {
            char shown[BFB_ARGS_SHOWN_SIZE];
            return bfb_args_fail(&c, BFB_ARGS_UNKNOWN_KEYWORD, "unknown keyword '%s'; allowed: gravity",
                                 bfb_args_shown(arg[i], shown));
        }
        const bfb_args_status s = bfb_args_gravity(&c, i, dimension, out->acceleration);
        if (s) return s;
        out->gravity = 1;
    }
    return BFB_ARGS_OK;
}
