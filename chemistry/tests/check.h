/* Minimal test helpers for the libbfbchem tests: CHECK counts failures and prints the
 * location; tests exit non-zero when any check failed. */
#ifndef BFBCHEM_CHECK_H
#define BFBCHEM_CHECK_H
#include "bfbchem.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int g_failures = 0;
static int g_checks = 0;

#define CHECK(cond, ...)                                                   \
  do {                                                                     \
    ++g_checks;                                                            \
    if (!(cond)) {                                                         \
      ++g_failures;                                                        \
      fprintf(stderr, "FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);      \
      fprintf(stderr, __VA_ARGS__);                                        \
      fprintf(stderr, "\n");                                               \
    }                                                                      \
  } while (0)

#define CHECK_RC(expr)                                                     \
  do {                                                                     \
    int rc_ = (expr);                                                      \
    CHECK(rc_ == BFBCHEM_SUCCESS, "%s -> %d (%s)", #expr, rc_, bfbchem_strerror(rc_)); \
  } while (0)

static inline double rel_diff(double a, double b) { return fabs(a - b) / fabs(b); }

static inline bfbchem_t *test_create(void) {
  bfbchem_t *c = NULL;
  int rc = bfbchem_create(&c, BFBCHEM_TEST_DATA_DIR "/therm.dat", BFBCHEM_TEST_DATA_DIR "/tran.dat",
                          BFBCHEM_TEST_DATA_DIR "/methanation.mech");
  if (rc) {
    fprintf(stderr, "cannot create: %s\n", bfbchem_last_error(NULL));
    exit(2);
  }
  return c;
}

static inline int test_finish(const char *name) {
  printf("%s: %d checks, %d failures\n", name, g_checks, g_failures);
  return g_failures ? 1 : 0;
}
#endif
