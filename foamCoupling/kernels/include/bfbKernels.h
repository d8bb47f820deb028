/* bfbKernels.h -- common definitions of the BFBcoupling numerical kernels.
 *
 * The kernels are the pure-C11 numerical core that the OpenFOAM coupling
 * library (libbfbCoupling) calls: drag, heat transfer, voidage, the implicit
 * momentum-exchange bookkeeping and particle location.  They know nothing of
 * OpenFOAM; meshes and particles come in as plain arrays.  SI units throughout.
 */
#ifndef BFB_KERNELS_H
#define BFB_KERNELS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Cell/face index type.  It is OpenFOAM's `label` for the default
 * WM_LABEL_SIZE=32 build of v1912, so labelList::cdata() can be passed without
 * a copy.  A 64-bit-label OpenFOAM build would silently reinterpret memory,
 * hence the hard error below (the C++ side includes this header after
 * OpenFOAM's, where WM_LABEL_SIZE is defined on the compiler command line). */
typedef int32_t bfb_label;
#if defined(WM_LABEL_SIZE) && (WM_LABEL_SIZE != 32)
#error "bfbcouplingkernels uses 32-bit labels; rebuild it for WM_LABEL_SIZE=64"
#endif

/* Return codes.  Every kernel that can fail returns one of these; 0 is success. */
enum bfb_status {
    BFB_OK = 0,
    BFB_EINVAL = -1,   /* an argument is out of its physical/valid range */
    BFB_EUNKNOWN = -2, /* a model name is not one of the allowed names */
    BFB_ERANGE = -3,   /* an output buffer is too small */
    BFB_ENOTFOUND = -4, /* a point is in no cell */
    BFB_EIO = -5        /* a file could not be written (bfbParticlesH5.h) */
};

/* Human-readable text for a status code (static storage, never NULL). */
const char *bfb_status_string(int status);

#ifdef __cplusplus
}
#endif
#endif /* BFB_KERNELS_H */
