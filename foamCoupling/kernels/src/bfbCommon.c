/* bfbCommon.c -- status strings shared by all kernels. */
#include "bfbKernels.h"

const char *bfb_status_string(int status)
{
    switch (status) {
    case BFB_OK: return "ok";
    case BFB_EINVAL: return "invalid argument";
    case BFB_EUNKNOWN: return "unknown model name";
    case BFB_ERANGE: return "output buffer too small";
    case BFB_ENOTFOUND: return "point not found in any cell";
    case BFB_EIO: return "file input/output failed";
    default: return "unknown status";
    }
}
