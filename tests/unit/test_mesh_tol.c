/* n from a tolerance (mesh_tol.c, fw_case_create_for_mesh_tol): the chosen
 * mesh's estimates meet the tolerance and bound the true errors, against
 * the closed forms of the steady state (a_inf, (1-gamma)W_inf) and of the
 * initial contact (a(0)); a case too thin for the first mesh; the
 * refusals. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>
#include "fw_test_cases.h"
#include "fw_test_util.h"

static double mesh_error(fw_case *c, fw_scalar key) {
  double e = NAN;
  assert_int_equal(fw_get_scalar_error(c, key, FW_ERROR_MESH, &e), FW_OK);
  return e;
}

/* The chosen case at N against the closed forms value(key_true): the
 * relative estimate at most tol, and between 1 and 3 times the true
 * relative error. */
static void check_bound(fw_case *c, fw_scalar key, fw_scalar key_true,
                        double tol) {
  double v = fwt_scalar(c, key), t = fwt_scalar(c, key_true);
  double est = mesh_error(c, key) / v, err = fabs(v / t - 1);
  print_message("key %d: estimate %.3g, true %.3g (%.2f)\n", (int)key, est,
                err, est / err);
  assert_true(est <= tol);
  assert_true(err <= est && est <= 3 * err);
}

/* The paper's punch at steady state (N = 1e7) for mesh_tol = 1e-3:
 * measured n = 425, estimates 2.6e-5 (a) and 8.4e-4 ((1-gamma)W), true
 * errors 1.2e-5 and 3.7e-4 (the estimate 2.25x the error: the factor of
 * safety 1.5 on Richardson's estimate). The set is unchanged. */
static void test_steady_state_punch(void **state) {
  (void)state;
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, 120, FW_SCHEME_BDF2);
  assert_non_null(p);
  fw_case *c = NULL;
  assert_int_equal(fw_case_create_for_mesh_tol(p, 1e7, 1e-3, &c), FW_OK);
  assert_string_equal(fw_params_errmsg(p), "");
  double n = fwt_scalar(c, FW_SCALAR_NODES), nodes_set = 0;
  print_message("punch: n = %g\n", n);
  assert_true(n > 120 && n < 1000);
  assert_int_equal(fw_params_get(p, FW_NODES, &nodes_set), FW_OK);
  assert_true(nodes_set == 120);
  assert_true(fwt_scalar(c, FW_SCALAR_N) == 1e7);
  check_bound(c, FW_SCALAR_A, FW_SCALAR_A_INF, 1e-3);
  check_bound(c, FW_SCALAR_W_REMOVED, FW_SCALAR_W_REMOVED_INF, 1e-3);
  fw_case_destroy(c);
  fw_params_destroy(p);
}

/* The Hertz cylinder (d = 0) at steady state for mesh_tol = 5e-4:
 * measured n = 520, estimates 2.3e-5 (a) and 4.6e-4 ((1-gamma)W), true
 * errors 1.0e-5 and 2.0e-4. */
static void test_steady_state_hertz(void **state) {
  (void)state;
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, 200, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_D_BAR, 0.0), FW_OK);
  fw_case *c = NULL;
  assert_int_equal(fw_case_create_for_mesh_tol(p, 1e7, 5e-4, &c), FW_OK);
  print_message("Hertz: n = %g\n", fwt_scalar(c, FW_SCALAR_NODES));
  check_bound(c, FW_SCALAR_A, FW_SCALAR_A_INF, 5e-4);
  check_bound(c, FW_SCALAR_W_REMOVED, FW_SCALAR_W_REMOVED_INF, 5e-4);
  fw_case_destroy(c);
  fw_params_destroy(p);
}

/* The extreme cases whose chosen meshes have elements of 1e-8 of a(0) at
 * c* and d, at steady state for mesh_tol = 1e-3 (measured: a thin slip
 * zone, Q* / (mu P) = 1e-3, n = 763, estimate / true 2.2 for a and W; a
 * nearly flat punch, d = R, n = 935, 2.3 and 2.1). Both runs failed mid-
 * way ("blocks shrank") before the kernel's short elements were summed
 * without cancellation. */
static void test_steady_state_extreme(void **state) {
  (void)state;
  const struct { const char *what; double Q_bar, d_bar, N; } cs[] = {
      {"Q*/(mu P) = 1e-3", (1 - 1e-3) * FWT_P_BAR, 0.002, 3e8},
      {"d = R", FWT_Q_BAR_HI, 1.0, 6e7}};
  for (int k = 0; k < 2; k++) {
    fw_params *p = fwt_paper_params(cs[k].Q_bar, 0, 200, FW_SCHEME_BDF2);
    assert_non_null(p);
    assert_int_equal(fw_params_set(p, FW_D_BAR, cs[k].d_bar), FW_OK);
    fw_case *c = NULL;
    assert_int_equal(fw_case_create_for_mesh_tol(p, cs[k].N, 1e-3, &c), FW_OK);
    print_message("%s: n = %g\n", cs[k].what, fwt_scalar(c, FW_SCALAR_NODES));
    check_bound(c, FW_SCALAR_A, FW_SCALAR_A_INF, 1e-3);
    check_bound(c, FW_SCALAR_W_REMOVED, FW_SCALAR_W_REMOVED_INF, 1e-3);
    fw_case_destroy(c);
    fw_params_destroy(p);
  }
}

/* N = 0 with a slip zone of 3.4e-4 of a(0) (Q* / (mu P) = 1e-3), too thin
 * for the first mesh of 50 elements (refused below 90): the search
 * doubles it, and a(0) meets the tolerance against its closed form. */
static void test_thin_slip_zone_initial(void **state) {
  (void)state;
  fw_params *p = fwt_paper_params((1 - 1e-3) * FWT_P_BAR, 0, 200,
                                  FW_SCHEME_BDF2);
  assert_non_null(p);
  fw_case *c = NULL;
  assert_int_equal(fw_case_create_for_mesh_tol(p, 0, 1e-5, &c), FW_OK);
  double n = fwt_scalar(c, FW_SCALAR_NODES);
  print_message("thin slip zone: n = %g\n", n);
  assert_true(n >= 90);
  check_bound(c, FW_SCALAR_A, FW_SCALAR_A0, 1e-5);
  fw_case_destroy(c);
  fw_params_destroy(p);
}

/* Bad arguments name the value; an unreachable tolerance names the least
 * estimate and its n; the set stays usable. */
static void test_refusals(void **state) {
  (void)state;
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, 200, FW_SCHEME_BDF2);
  assert_non_null(p);
  fw_case *c = (fw_case *)p; /* overwritten with NULL on every failure */
  assert_int_equal(fw_case_create_for_mesh_tol(NULL, 0, 1e-3, &c), FW_ERR_NULL);
  assert_null(c);
  assert_int_equal(fw_case_create_for_mesh_tol(p, 0, 1e-3, NULL), FW_ERR_NULL);
  const double bad_N[] = {-1, INFINITY, NAN};
  for (int k = 0; k < 3; k++) {
    assert_int_equal(fw_case_create_for_mesh_tol(p, bad_N[k], 1e-3, &c),
                     FW_ERR_BAD_ARGUMENT);
    assert_non_null(strstr(fw_params_errmsg(p), "N = "));
  }
  const double bad_tol[] = {0, 1, -1e-3, NAN};
  for (int k = 0; k < 4; k++) {
    assert_int_equal(fw_case_create_for_mesh_tol(p, 0, bad_tol[k], &c),
                     FW_ERR_BAD_ARGUMENT);
    assert_non_null(strstr(fw_params_errmsg(p), "mesh_tol = "));
  }
  /* a(0) at n = 2000 is good to about 3e-7 */
  assert_int_equal(fw_case_create_for_mesh_tol(p, 0, 1e-12, &c), FW_ERR_MESH);
  assert_null(c);
  assert_non_null(strstr(fw_params_errmsg(p), "nodes = 2000"));
  assert_non_null(strstr(fw_params_errmsg(p), "mesh_tol = 1e-12"));
  assert_int_equal(fw_case_create(p, &c), FW_OK); /* still usable */
  fw_case_destroy(c);
  fw_params_destroy(p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_steady_state_punch),
      cmocka_unit_test(test_steady_state_hertz),
      cmocka_unit_test(test_steady_state_extreme),
      cmocka_unit_test(test_thin_slip_zone_initial),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
