/* A tiny assert helper for C unit tests: no framework, one header.
 *   BFB_CHECK(cond)                    - fails the test if cond is false
 *   BFB_CHECK_CLOSE(a, b, rel_tol)     - |a-b| <= rel_tol*max(|a|,|b|)
 *   return bfb_check_summary("name");  - prints 'N passed, N failed', exit code */
#ifndef BFB_CHECK_H
#define BFB_CHECK_H
#include <math.h>
#include <stdio.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int bfb_check_passed = 0, bfb_check_failed = 0;

#define BFB_CHECK(cond)                                                             \
    do {                                                                            \
        if (cond) {                                                                 \
            ++bfb_check_passed;                                                     \
        } else {                                                                    \
            ++bfb_check_failed;                                                     \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                           \
    } while (0)

#define BFB_CHECK_CLOSE(a, b, rel_tol)                                                  \
    do {                                                                                \
        const double bfb_a_ = (a), bfb_b_ = (b);                                        \
        const double bfb_scale_ = fmax(fabs(bfb_a_), fabs(bfb_b_));                     \
        if (fabs(bfb_a_ - bfb_b_) <= (rel_tol) * bfb_scale_ || bfb_a_ == bfb_b_) {      \
            ++bfb_check_passed;                                                         \
        } else {                                                                        \
            ++bfb_check_failed;                                                         \
            fprintf(stderr, "%s:%d: %s = %.17g, %s = %.17g, relative difference %.3g > %.3g\n", \
                    __FILE__, __LINE__, #a, bfb_a_, #b, bfb_b_,                         \
                    fabs(bfb_a_ - bfb_b_) / bfb_scale_, (double)(rel_tol));             \
        }                                                                               \
    } while (0)

static inline int bfb_check_summary(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, bfb_check_passed, bfb_check_failed);
    return bfb_check_failed == 0 ? 0 : 1;
}
#endif
