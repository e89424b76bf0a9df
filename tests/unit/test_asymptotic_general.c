/* Unit tests of asymptotic_general.c: p_inf (5.1), w_inf (5.7), a_inf and
 * (1 - gamma) W_inf of a general profile by quadrature, scaled units, against
 *   - the closed forms of asymptotic.c for the flat punch with rounded edges
 *     (as a function, and as a table with d on a knot, which Steffen's
 *     spline reproduces exactly) and the Hertz cylinder;
 *   - the power-law punch f = A x^4, solved here independently: the outer
 *     Hilbert transform of its pi-bar(x, c) is 4A (x^3 - k (c^2/2 + x^2)),
 *     k = sqrt(x^2 - c^2), so Phi' = 4A k (c^2/2 + x^2) - (P - Q)/k and
 *       Phi(x) - Phi(c) = 4A [c^2 I0 / 2 + I2] - (P - Q) acosh(x/c),
 *       I0 = (x k - c^2 acosh(x/c))/2,
 *       I2 = x (2x^2 - c^2) k / 8 - c^4 acosh(x/c) / 8;
 *     a_inf by bisection here, W_inf = int (x - c) Phi' by GSL qagp here.
 * Tolerances: functions through cquad (relative target 1e-11): 1e-10 on
 * a_inf, W_inf and the fields, 10 x the target (measured below 1e-12);
 * exact tables through Gauss-Legendre, rounding only: 256 eps on a_inf and
 * the fields (measured below 40 eps); W_inf is a difference of O(1) terms
 * that leaves O(1e-2): 1e-11 relative (measured below 3e-14). */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"
#include "fw_test_profiles.h"

#define FN_TOL 1e-10
#define TABLE_TOL (256 * FW_EPS)
#define TABLE_W_TOL 1e-11

typedef struct { double A, d; int power4; } shape;

static int shape_fn(double x, void *user, double *f, double *fp) {
  const shape *s = user;
  if (s->power4) {
    *f = s->A * x * x * x * x;
    *fp = 4 * s->A * x * x * x;
  } else {
    double u = x > s->d ? x - s->d : 0.0;
    *f = 0.5 * u * u;
    *fp = u;
  }
  return 0;
}

static fw_gprofile *function_profile(shape *s) {
  fw_gprofile *gp = NULL;
  char msg[FW_MSG_LEN];
  assert_int_equal(fw_gprofile_function(shape_fn, s, &gp, msg), FW_OK);
  assert_int_equal(fw_gprofile_prepare(gp, 1.0, msg), FW_OK);
  return gp;
}


/* The general path against asymptotic.c for (7.1) with d, at P, Q. */
static void check_against_closed(fw_gprofile *gp, double d, double P,
                                 double Q, double tol, double wtol) {
  char msg[FW_MSG_LEN];
  double c, a, W, a_ref, W_ref;
  assert_int_equal(fw_halfwidth_solve(Q, d, &c, msg), FW_OK);
  assert_int_equal(fw_gasym_solve(gp, P, Q, c, &a, &W, msg), FW_OK);
  assert_int_equal(fw_asym_solve(P, Q, d, c, &a_ref, &W_ref, msg), FW_OK);
  assert_close(a, a_ref, tol, 0);
  assert_close(W, W_ref, wtol, 0);
  double w0 = fw_asym_wear_removed(0.5 * (c + a), P, Q, d, c, a_ref);
  for (int j = 0; j <= 20; j++) {
    double x = c + (a_ref - c) * j / 20.0, w, p;
    assert_int_equal(fw_gasym_wear_removed(gp, x, P, Q, c, a_ref, &w, msg),
                     FW_OK);
    assert_close(w, fw_asym_wear_removed(x, P, Q, d, c, a_ref), 0, tol * w0);
    double xi = c * j / 21.0;
    assert_int_equal(fw_gasym_pressure(gp, xi, P, Q, c, &p, msg), FW_OK);
    assert_close(p, fw_asym_pressure(xi, P, Q, d, c), tol, 0);
  }
}

static void test_punch_and_hertz_functions(void **state) {
  (void)state;
  shape s = {0, 0.4, 0};
  fw_gprofile *gp = function_profile(&s);
  check_against_closed(gp, 0.4, 1.0, 0.3, FN_TOL, FN_TOL);
  fw_gprofile_free(gp);
  s.d = 0.0;
  gp = function_profile(&s);
  check_against_closed(gp, 0.0, 0.5, 0.3, FN_TOL, FN_TOL);
  fw_gprofile_free(gp);
}

static void test_punch_table(void **state) {
  (void)state;
  fw_gprofile *gp = fwt_punch_table(0.4, 4.0, 160);
  check_against_closed(gp, 0.4, 1.0, 0.3, TABLE_TOL, TABLE_W_TOL);
  fw_gprofile_free(gp);
}

/* ---- the power law f = A x^4, closed forms written here */

typedef struct { double A, c, PQ; } pow4;

static double pow4_gap(double x, const pow4 *s) {
  double c = s->c, k = sqrt(x * x - c * c), ac = acosh(x / c);
  double I0 = 0.5 * (x * k - c * c * ac);
  double I2 = x * (2 * x * x - c * c) * k / 8 - c * c * c * c * ac / 8;
  return 4 * s->A * (0.5 * c * c * I0 + I2) - s->PQ * ac;
}

static double pow4_volume_integrand(double x, void *par) {
  const pow4 *s = par;
  double k = sqrt(x * x - s->c * s->c);
  if (k == 0) return 0.0; /* (x - c) / k -> 0 */
  return (x - s->c) *
         (4 * s->A * k * (0.5 * s->c * s->c + x * x) - s->PQ / k);
}

static void test_power_law(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  shape s = {0.8, 0, 1};
  fw_gprofile *gp = function_profile(&s);
  const double P = 0.5, Q = 0.2;
  /* c from load(c) = 1.5 A c^4 (the Gamma formula at k = 4) */
  double c = pow(Q / (1.5 * s.A), 0.25), a, W;
  assert_int_equal(fw_gasym_solve(gp, P, Q, c, &a, &W, msg), FW_OK);
  pow4 ps = {s.A, c, P - Q};
  double lo = c * (1 + 1e-9), hi = 4 * c; /* gap < 0 at lo, > 0 at hi */
  assert_true(pow4_gap(lo, &ps) < 0 && pow4_gap(hi, &ps) > 0);
  for (int it = 0; it < 200 && hi - lo > 4 * FW_EPS * hi; it++) {
    double m = 0.5 * (lo + hi);
    if (pow4_gap(m, &ps) < 0) lo = m; else hi = m;
  }
  assert_close(a, 0.5 * (lo + hi), FN_TOL, 0);
  double br[2] = {c, a}, err;
  qabs_scale = W;
  double W_ref = quad(pow4_volume_integrand, &ps, br, 2, &err);
  qabs_scale = 0;
  assert_close(W, W_ref, FN_TOL, 2 * err);
  for (int j = 1; j < 20; j++) {
    double x = c + (a - c) * j / 20.0, w, p, xi = c * j / 20.0;
    assert_int_equal(fw_gasym_wear_removed(gp, x, P, Q, c, a, &w, msg), FW_OK);
    assert_close(w, -pow4_gap(x, &ps), FN_TOL, 0);
    assert_int_equal(fw_gasym_pressure(gp, xi, P, Q, c, &p, msg), FW_OK);
    assert_close(p, 4 * s.A / M_PI * sqrt(c * c - xi * xi) *
                            (0.5 * c * c + xi * xi) +
                        (P - Q) / (M_PI * sqrt(c * c - xi * xi)),
                 FN_TOL, 0);
  }
  /* outside (c*, a_inf) the wear is 0, the pressure 0 beyond c* */
  double w, p;
  assert_int_equal(fw_gasym_wear_removed(gp, 0.5 * c, P, Q, c, a, &w, msg),
                   FW_OK);
  assert_true(w == 0);
  assert_int_equal(fw_gasym_pressure(gp, 1.01 * c, P, Q, c, &p, msg), FW_OK);
  assert_true(p == 0);
  /* Q* / (mu P) = (P - Q)/P below 1e-4: refused as for the closed forms */
  assert_int_equal(fw_gasym_solve(gp, P, P * (1 - 1e-5), c, &a, &W, msg),
                   FW_ERR_DOMAIN);
  fw_gprofile_free(gp);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_punch_and_hertz_functions),
      cmocka_unit_test(test_punch_table),
      cmocka_unit_test(test_power_law),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
