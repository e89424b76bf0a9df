/* Profiles as general (tabulated) profiles for the unit tests of the
 * quadrature path: the flat punch with rounded edges (7.1) as a table.
 * Include after fw_case.h and fw_test_util.h. */
#ifndef FW_TEST_PROFILES_H
#define FW_TEST_PROFILES_H
#include <stdlib.h>

/* The flat punch as a table of n + 1 uniform points on [0, xe], prepared
 * for R = 1 (d on a knot when xe / d is a whole multiple of 1 / n). */
static inline fw_gprofile *fwt_punch_table(double d, double xe, int n) {
  double *x = malloc(sizeof *x * (n + 1)), *f = malloc(sizeof *f * (n + 1));
  assert_non_null(x);
  assert_non_null(f);
  for (int k = 0; k <= n; k++) {
    x[k] = xe * k / n;
    f[k] = x[k] > d ? 0.5 * (x[k] - d) * (x[k] - d) : 0.0;
  }
  fw_gprofile *gp = NULL;
  char msg[FW_MSG_LEN];
  assert_int_equal(fw_gprofile_table((size_t)n + 1, x, f, &gp, msg), FW_OK);
  assert_int_equal(fw_gprofile_prepare(gp, 1.0, msg), FW_OK);
  free(x);
  free(f);
  return gp;
}
#endif
