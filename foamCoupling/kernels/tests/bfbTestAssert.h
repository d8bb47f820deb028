/* bfbTestAssert.h -- minimal test helpers: count failures, print where. */
#ifndef BFB_TEST_ASSERT_H
#define BFB_TEST_ASSERT_H

#include <math.h>
#include <stdio.h>

static int bfb_test_failures = 0;
static int bfb_test_checks = 0;

#define CHECK(cond)                                                              \
    do {                                                                         \
        ++bfb_test_checks;                                                       \
        if (!(cond)) {                                                           \
            ++bfb_test_failures;                                                 \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                        \
    } while (0)

/* |a - b| <= rtol |b| + atol, and neither is NaN. */
#define CHECK_CLOSE(a, b, rtol, atol)                                            \
    do {                                                                         \
        double a_ = (a), b_ = (b);                                               \
        ++bfb_test_checks;                                                       \
        if (!(fabs(a_ - b_) <= (rtol) * fabs(b_) + (atol))) {                    \
            ++bfb_test_failures;                                                 \
            fprintf(stderr, "%s:%d: CHECK_CLOSE failed: %s = %.17g vs %s = %.17g (rel %.3g)\n", \
                    __FILE__, __LINE__, #a, a_, #b, b_,                          \
                    b_ != 0.0 ? fabs(a_ - b_) / fabs(b_) : fabs(a_ - b_));       \
        }                                                                        \
    } while (0)

#define CHECK_REL(a, b, rtol) CHECK_CLOSE(a, b, rtol, 0.0)

static int bfb_test_report(const char *name)
{
    printf("%s: %d checks, %d failures\n", name, bfb_test_checks, bfb_test_failures);
    return bfb_test_failures ? 1 : 0;
}

#endif
