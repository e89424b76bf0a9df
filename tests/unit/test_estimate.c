/* The mesh-error estimates (estimate.c): Richardson against the companion
 * on 2n elements (nested), checked against the closed form a(0) and against a run
 * on 4n elements, and the argument checks of the error getters. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "fw_test_cases.h"
#include "fw_test_util.h"

static fw_case *make_refined(int nodes, int refine) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, nodes, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_RTOL, 1e-4), FW_OK);
  assert_int_equal(fw_params_set(p, FW_MESH_REFINE, refine), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

static fw_case *make(int nodes) { return make_refined(nodes, 0); }

static double mesh_error(fw_case *c, fw_scalar key) {
  double e = NAN;
  assert_int_equal(fw_get_scalar_error(c, key, FW_ERROR_MESH, &e), FW_OK);
  assert_true(e >= 0 && isfinite(e));
  return e;
}

/* At N = 0 the true error of a(0) is known (closed form): the estimate
 * 1.5 x 2 |a(n) - a(2n)| bounds it within 3x (second order: 2.25x;
 * measured 2.23). FW_SCALAR_A0_DISCRETE reports that true error itself.
 * Later the estimate bounds the difference to a run on 4n elements, e,
 * and is at most 4 e: for an error of order 1 or more, e is 3/4 to 15/16
 * of the true error, which the estimate puts at 2.25 to 3 times (measured
 * 1.75 to 3.75 at N = 1e3 and 1e4). */
static void test_mesh_error_bounds(void **state) {
  (void)state;
  const int n = 60;
  fw_case *c = make(n), *ref = make(4 * n);
  assert_int_equal(fw_estimate_mesh_error(c), FW_OK);
  double a0 = fwt_scalar(c, FW_SCALAR_A0), err = fabs(fwt_scalar(c, FW_SCALAR_A) - a0);
  double est = mesh_error(c, FW_SCALAR_A), e0 = mesh_error(c, FW_SCALAR_A0_DISCRETE);
  printf("N = 0: a error %.3e, estimate %.3e (%.2f)\n", err, est, est / err);
  assert_true(fabs(e0 - err) <= 1e-12 * a0); /* the same, by rounding */
  assert_true(err <= est && est <= 3 * err);
  const double Ns[2] = {1e3, 1e4};
  const fw_scalar keys[2] = {FW_SCALAR_A, FW_SCALAR_W};
  for (int k = 0; k < 2; k++) {
    assert_int_equal(fw_advance(c, Ns[k]), FW_OK);
    assert_int_equal(fw_advance(ref, Ns[k]), FW_OK);
    assert_int_equal(fw_estimate_mesh_error(c), FW_OK);
    for (int q = 0; q < 2; q++) {
      double e = fabs(fwt_scalar(c, keys[q]) - fwt_scalar(ref, keys[q]));
      double s = mesh_error(c, keys[q]);
      printf("N = %g, %s: error %.3e, estimate %.3e (%.2f)\n", Ns[k],
             q ? "W" : "a", e, s, s / e);
      assert_true(e <= s && s <= 4 * e);
    }
  }
  fw_case_destroy(ref);
  fw_case_destroy(c);
}

/* The error getters' arguments: the mesh part needs the companion at this
 * N; unknown keys, kinds and fields are refused; the total is the sum. */
static void test_error_getters(void **state) {
  (void)state;
  fw_case *c = make(40);
  double e, x[2] = {0, 1e-3}, out[2];
  assert_int_equal(fw_get_scalar_error(NULL, FW_SCALAR_A, FW_ERROR_TIME, &e),
                   FW_ERR_NULL);
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_A, FW_ERROR_TIME, NULL),
                   FW_ERR_NULL);
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_A, FW_ERROR_MESH, &e),
                   FW_ERR_DOMAIN);
  assert_non_null(strstr(fw_case_errmsg(c), "fw_estimate_mesh_error"));
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_STEPS, FW_ERROR_TIME, &e),
                   FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_A, (fw_error_kind)7, &e),
                   FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_field_error(c, FW_FIELD_PRESSURE, FW_ERROR_TIME, 2,
                                      NULL, out), FW_ERR_NULL);
  assert_int_equal(fw_get_field_error(c, FW_FIELD_SLIP, FW_ERROR_TIME, 2, x,
                                      out), FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_field_error(c, (fw_field)9, FW_ERROR_MESH, 2, x,
                                      out), FW_ERR_BAD_ARGUMENT);
  x[1] = NAN;
  assert_int_equal(fw_get_field_error(c, FW_FIELD_WEAR, FW_ERROR_TIME, 2, x,
                                      out), FW_ERR_BAD_ARGUMENT);
  x[1] = 1e-3;
  assert_int_equal(fw_advance(c, 100), FW_OK);
  assert_int_equal(fw_estimate_mesh_error(c), FW_OK);
  for (int f = FW_FIELD_PRESSURE; f <= FW_FIELD_WEAR; f++) {
    double t[2], m[2], s[2];
    assert_int_equal(fw_get_field_error(c, (fw_field)f, FW_ERROR_MESH, 2, x, m),
                     FW_OK);
    if (f == FW_FIELD_SLIP) continue;
    assert_int_equal(fw_get_field_error(c, (fw_field)f, FW_ERROR_TIME, 2, x, t),
                     FW_OK);
    assert_int_equal(fw_get_field_error(c, (fw_field)f, FW_ERROR_TOTAL, 2, x, s),
                     FW_OK);
    for (int i = 0; i < 2; i++) assert_true(s[i] == t[i] + m[i] && s[i] >= 0);
  }
  assert_int_equal(fw_advance(c, 200), FW_OK); /* the companion is behind */
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_W, FW_ERROR_TOTAL, &e),
                   FW_ERR_DOMAIN);
  fw_case_destroy(c);
  /* the companion needs 2n <= 4000 */
  fw_case *big = make(2001);
  assert_int_equal(fw_estimate_mesh_error(big), FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(big), "4002"));
  fw_case_destroy(big);
}

/* The fields' mesh part is 1.5 x 2 |v(n) - v(2n)| against the companion on
 * the case's mesh with every element split in two: the same as against a
 * case made with FW_MESH_REFINE = 1 and brought to the same N, to
 * rounding (both step alike). FW_SCALAR_NODES counts the refined mesh's
 * elements. */
static void test_companion_is_the_refined_mesh(void **state) {
  (void)state;
  fw_case *c = make(60), *r = make_refined(60, 1);
  assert_true(fwt_scalar(r, FW_SCALAR_NODES) == 120);
  assert_int_equal(fw_advance(c, 1e3), FW_OK);
  assert_int_equal(fw_advance(r, 1e3), FW_OK);
  assert_int_equal(fw_estimate_mesh_error(c), FW_OK);
  double a = fwt_scalar(c, FW_SCALAR_A), x[8], m[8], v[8], vr[8];
  for (int i = 0; i < 8; i++) x[i] = 0.95 * a * i / 7;
  for (int f = FW_FIELD_PRESSURE; f <= FW_FIELD_WEAR; f++) {
    assert_int_equal(fw_get_field_error(c, (fw_field)f, FW_ERROR_MESH, 8, x, m),
                     FW_OK);
    assert_int_equal(fw_get_field(c, (fw_field)f, 8, x, v), FW_OK);
    assert_int_equal(fw_get_field(r, (fw_field)f, 8, x, vr), FW_OK);
    double scale = 0;
    for (int i = 0; i < 8; i++) scale = fmax(scale, fabs(v[i]));
    for (int i = 0; i < 8; i++)
      assert_close(m[i], 3.0 * fabs(v[i] - vr[i]), 0, 1e-10 * scale);
  }
  fw_case_destroy(r);
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_mesh_error_bounds),
      cmocka_unit_test(test_companion_is_the_refined_mesh),
      cmocka_unit_test(test_error_getters),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
