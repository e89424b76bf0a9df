/* The one tolerance helper of the unit tests (CMocka 1.1.5's
 * assert_float_equal casts to float). GSL's default error handler, which
 * aborts, stays installed in every test program: a library path that
 * reached it would fail the test. */
#ifndef FW_TEST_UTIL_H
#define FW_TEST_UTIL_H
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ctype.h>
#include <cmocka.h>
#include "fretwear.h"

/* |got - want| <= rtol |want| + atol; on failure print both and the ratio. */
#define assert_close(got, want, rtol, atol) \
  fw_assert_close_impl((got), (want), (rtol), (atol), #got, __FILE__, __LINE__)

static inline void fw_assert_close_impl(double got, double want, double rtol,
                                        double atol, const char *expr,
                                        const char *file, int line) {
  double err = fabs(got - want);
  double tol = rtol * fabs(want) + atol;
  if (!(err <= tol) || !isfinite(got)) {
    print_error("%s = %.17g, want %.17g: |err| = %.3g > tol = %.3g\n", expr,
                got, want, err, tol);
    _fail(file, line);
  }
}

/* A scalar of a case that must be there (the test fails otherwise). */
static inline double fwt_scalar(fw_case *c, fw_scalar key) {
  double v = NAN;
  assert_int_equal(fw_get_scalar(c, key, &v), FW_OK);
  return v;
}

/* The message names the value v: its %g spelling occurs in it, or a
 * number in it reads back as v exactly (in whatever digits it is written:
 * 0.6, 0.59999999999999998). */
static inline int fwt_names_value(const char *msg, double v) {
  char g[64];
  snprintf(g, sizeof g, "%g", v);
  if (strstr(msg, g) != NULL)
    return 1;
  if (!isfinite(v))
    return 0;
  for (const char *s = msg; *s != '\0'; s++) {
    char *end;
    if ((s > msg && (isalnum((unsigned char)s[-1]) || s[-1] == '.' ||
                     s[-1] == '-' || s[-1] == '+')) ||
        !(isdigit((unsigned char)*s) || *s == '-' || *s == '+' || *s == '.'))
      continue;
    if (strtod(s, &end) == v && end > s)
      return 1;
  }
  return 0;
}

/* Machine epsilon multiples used across the tests. */
#define FW_EPS 2.220446049250313e-16
#endif
