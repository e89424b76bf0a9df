/* Unit tests of profile_table.c: the checks of a tabulated profile (each
 * refusal names the entry and value), the f(0) offset, and the properties
 * of Steffen's interpolant the method relies on: it passes through the
 * data, is non-decreasing with f' >= 0 on non-decreasing data, keeps a flat
 * base exactly flat, is C1, is exact for a parabola (the spline of the even
 * extension), and continues linearly beyond the table. The
 * public setter refuses a bad table and keeps the set as it was. */
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_interp.h>
#include "fw_case.h"
#include "fw_test_util.h"

#define N 12
/* A measured-style table: flat to 0.3, then rising unevenly (monotone). */
static const double TX[N] = {0, 0.1, 0.2, 0.3, 0.45, 0.5, 0.62, 0.8,
                             0.9, 1.1, 1.3, 1.6};
static const double TF[N] = {2.0, 2.0, 2.0, 2.0, 2.004, 2.01, 2.02, 2.08,
                             2.08, 2.2, 2.45, 2.9};

static void expect_refused(size_t n, const double *x, const double *f,
                           int status, const char *needle) {
  char msg[FW_MSG_LEN] = "";
  fw_table *t = NULL;
  assert_int_equal(fw_table_create(n, x, f, &t, msg), status);
  assert_null(t);
  if (!strstr(msg, needle)) {
    print_error("message '%s' lacks '%s'\n", msg, needle);
    fail();
  }
}

static void test_refusals(void **state) {
  (void)state;
  double x[N], f[N];
  memcpy(x, TX, sizeof x);
  memcpy(f, TF, sizeof f);
  expect_refused(3, x, f, FW_ERR_BAD_PARAM, "3 points, at least 4");
  expect_refused(N, NULL, f, FW_ERR_NULL, "NULL");
  x[0] = 0.05;
  expect_refused(N, x, f, FW_ERR_BAD_PARAM, "point 1 has x = 0.05");
  x[0] = 0;
  x[5] = 0.45;
  expect_refused(N, x, f, FW_ERR_BAD_PARAM, "point 6 has x = 0.45");
  x[5] = 0.5;
  f[7] = 2.019;
  expect_refused(N, x, f, FW_ERR_BAD_PARAM, "point 8 has f = 2.019");
  f[7] = NAN;
  expect_refused(N, x, f, FW_ERR_BAD_PARAM, "point 8");
  f[7] = 2.08;
  x[N - 1] = HUGE_VAL;
  expect_refused(N, x, f, FW_ERR_BAD_PARAM, "not finite");
  x[N - 1] = 1.6;
  for (int k = 0; k < N; k++) f[k] = 1.5;
  expect_refused(N, x, f, FW_ERR_BAD_PARAM, "f is constant (1.5)");
}

/* The public setter: a refused table leaves the set's profile as it was. */
static void test_setter_keeps_set(void **state) {
  (void)state;
  fw_params *prm = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_DIMENSIONLESS, &prm), FW_OK);
  assert_int_equal(fw_params_set_profile_table(prm, N, TX, TF), FW_OK);
  const fw_gprofile *gp = fw_params_profile(prm);
  assert_non_null(gp);
  assert_int_equal(fw_params_set_profile_table(prm, 2, TX, TF),
                   FW_ERR_BAD_PARAM);
  assert_ptr_equal(fw_params_profile(prm), gp);
  assert_non_null(strstr(fw_params_errmsg(prm), "at least 4"));
  assert_int_equal(fw_params_set_profile_table(NULL, N, TX, TF), FW_ERR_NULL);
  assert_int_equal(fw_params_clear_profile(prm), FW_OK);
  assert_null(fw_params_profile(prm));
  fw_params_destroy(prm);
}

/* Through the data (f(0) subtracted, exactly), monotone, C1, flat base
 * exactly 0, linear beyond the end. */
static void test_interpolant(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  fw_table *t = NULL;
  assert_int_equal(fw_table_create(N, TX, TF, &t, msg), FW_OK);
  assert_true(fw_table_flat(t) == 0.3);
  assert_true(fw_table_end(t) == 1.6);
  double f, fp;
  for (int k = 0; k < N; k++) {
    fw_table_eval(t, TX[k], &f, &fp);
    assert_close(f, TF[k] - TF[0], 2 * FW_EPS, 0); /* only the offset rounds */
    assert_true(fp >= 0);
  }
  double fprev = -1, fpprev = 0;
  for (int i = 0; i <= 16000; i++) {
    double x = 1.6 * i / 16000;
    fw_table_eval(t, x, &f, &fp);
    assert_true(f >= fprev);
    assert_true(fp >= 0);
    if (x <= 0.3) assert_true(f == 0 && fp == 0);
    /* C1: f' changes by O(h f'') between neighbours (f'' < 100 here) */
    if (i > 0) assert_true(fabs(fp - fpprev) <= 100 * 1.6 / 16000);
    fprev = f;
    fpprev = fp;
  }
  double fe, se;
  fw_table_eval(t, 1.6, &fe, &se);
  fw_table_eval(t, 2.1, &f, &fp);
  assert_close(fp, se, 0, 0);
  assert_close(f, fe + 0.5 * se, 4 * FW_EPS, 0);
  /* the copy evaluates bit for bit the same */
  fw_table *u = NULL;
  assert_int_equal(fw_table_copy(t, &u, msg), FW_OK);
  double g, gp;
  for (int i = 0; i <= 100; i++) {
    fw_table_eval(t, 0.017 * i, &f, &fp);
    fw_table_eval(u, 0.017 * i, &g, &gp);
    assert_true(f == g && fp == gp);
  }
  fw_table_free(u);
  fw_table_free(t);
}

/* The spline of the even extension reproduces a parabola exactly, the
 * first interval included (f'(0) = 0 by symmetry; Steffen's one-sided end
 * slope would err by O(h) there), up to the last interval, where that end
 * slope is used: f and f' to a few eps of their size. */
static void test_parabola_exact(void **state) {
  (void)state;
  double x[25], f[25], fv, fp;
  for (int k = 0; k < 25; k++) {
    x[k] = 0.125 * k;
    f[k] = 0.5 * x[k] * x[k];
  }
  char msg[FW_MSG_LEN];
  fw_table *t = NULL;
  assert_int_equal(fw_table_create(25, x, f, &t, msg), FW_OK);
  for (int i = 0; i <= 2875; i++) {
    double xi = 2.875 * i / 2875;
    fw_table_eval(t, xi, &fv, &fp);
    assert_close(fv, 0.5 * xi * xi, 0, 16 * FW_EPS);
    assert_close(fp, xi, 0, 16 * FW_EPS);
  }
  fw_table_free(t);
}

/* The library's Steffen cubic (monotone_cubic.c) against GSL's
 * gsl_interp_steffen, a second implementation of the same method, on
 * uneven knots with monotone, flat and non-monotone stretches (turning
 * points, where the slope is set to 0) and 0 <= y: value and derivative at
 * 2000 points, including the knots, agree to 16 eps of the data's scale
 * (measured 4.6e-16 and 1.7e-15). */
static void test_cubic_matches_gsl(void **state) {
  (void)state;
  enum { K = 23, Q = 2000 };
  double x[K], y[K], yp[K];
  unsigned r = 12345;
  x[0] = 0;
  for (int k = 1; k < K; k++) {
    r = r * 1103515245u + 12345u;
    x[k] = x[k - 1] + 0.1 + (r >> 16) % 1000 / 500.0;
  }
  for (int k = 0; k < K; k++)
    y[k] = k < 4 ? 1.0 : k < 12 ? 1.0 + x[k] * x[k] : 5.0 + sin(x[k]);
  fw_cubic_slopes(K, x, y, yp);
  gsl_interp *g = gsl_interp_alloc(gsl_interp_steffen, K);
  assert_non_null(g);
  gsl_interp_init(g, x, y, K);
  double scale = 0, err_f = 0, err_d = 0;
  for (int k = 0; k < K; k++) scale = fmax(scale, fabs(y[k]));
  for (int q = 0; q <= Q; q++) {
    double xq = x[K - 1] * q / Q, f, fp;
    if (q % 100 == 0) xq = x[(q / 100) % K]; /* knots too */
    fw_cubic_eval(K, x, y, yp, xq, &f, &fp);
    err_f = fmax(err_f, fabs(f - gsl_interp_eval(g, x, y, xq, NULL)));
    err_d = fmax(err_d, fabs(fp - gsl_interp_eval_deriv(g, x, y, xq, NULL)));
  }
  gsl_interp_free(g);
  print_message("Steffen against GSL: f %.2e, f' %.2e of max |y|\n",
                err_f / scale, err_d / scale);
  assert_true(err_f <= 16 * FW_EPS * scale);
  assert_true(err_d <= 16 * FW_EPS * scale);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_refusals),
      cmocka_unit_test(test_setter_keeps_set),
      cmocka_unit_test(test_interpolant),
      cmocka_unit_test(test_parabola_exact),
      cmocka_unit_test(test_cubic_matches_gsl),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
