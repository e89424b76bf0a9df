/* Unit tests of stick_general.c: the half-width equation (3.7) and the
 * bounded pressure pi-bar(x, a) (3.6) of a general profile by quadrature,
 * dimensionless (R = 1), against
 *   - the closed forms of profile.c for the flat punch with rounded edges
 *     (7.1) and the Hertz cylinder, given as functions and as tables with d
 *     on a knot (Steffen's spline then is the profile itself: only the
 *     quadrature is tested);
 *   - the power-law punch f = A |x|^k, solved here independently: with
 *     t = a sin(theta) the load is
 *       load(a) = (2/pi) A k a^k int_0^{pi/2} sin^k = A k a^k
 *                 Gamma((k+1)/2) / (sqrt(pi) Gamma(k/2 + 1))
 *     (k = 2, A = 1/2: a^2/2, Hertz). Dimensional, with f = A x^k,
 *     P-bar = 2P/(pi R E*), E* = E/(2(1 - nu^2)), x-bar = x/R:
 *       P = sqrt(pi) E* A a^k Gamma((k+1)/2) / Gamma(k/2),
 *     which for k = 2, A = 1/(2R) is a^2 = 4PR/(pi E*) (method notes).
 *     For k = 4 the divided difference
 *     (t^3 - x^3)/(t - x) = t^2 + t x + x^2 integrates to pi (a^2/2 + x^2):
 *       pi-bar(x, a) = (4 A/pi) sqrt(a^2 - x^2) (a^2/2 + x^2);
 *   - the load condition int_{-a}^{a} pi-bar(x, a) dx = load(a) for a
 *     profile without a closed-form pressure (k = 1.5), by GSL qagp here.
 * Tolerances: functions go through cquad with the relative target 1e-11
 * (profile_general.c); its error estimate is an estimate, so 10 x that,
 * 1e-10 (measured: below 1e-11). Tables with exact data go through 8-point
 * Gauss-Legendre on each panel, exact but for rounding, in the sum over a
 * few hundred panels and in the closed form (its log terms cancel near
 * x = d): measured up to 52 eps relative, 128 eps allowed. */
#include <gsl/gsl_sf_gamma.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"
#include "fw_test_profiles.h"

#define FN_TOL 1e-10
#define TABLE_TOL (128 * FW_EPS)

typedef struct { double A, k, d; int fail_rc; double fail_at; } shape;

/* A x^k, or the flat punch (7.1) when k = 0 (flat half-width d); returns
 * fail_rc at x >= fail_at. */
static int shape_fn(double x, void *user, double *f, double *fp) {
  const shape *s = user;
  if (x >= s->fail_at) return s->fail_rc;
  if (s->k == 0) {
    double u = x > s->d ? x - s->d : 0.0;
    *f = 0.5 * u * u;
    *fp = u;
  } else {
    *f = s->A * pow(x, s->k);
    *fp = s->A * s->k * pow(x, s->k - 1);
  }
  return 0;
}

static fw_gprofile *function_profile(shape *s) {
  fw_gprofile *gp = NULL;
  char msg[FW_MSG_LEN];
  s->fail_at = HUGE_VAL;
  assert_int_equal(fw_gprofile_function(shape_fn, s, &gp, msg), FW_OK);
  assert_int_equal(fw_gprofile_prepare(gp, 1.0, msg), FW_OK);
  return gp;
}


/* load, half-width and pressure of gp against the closed forms of (7.1). */
static void check_punch(fw_gprofile *gp, double d, double tol) {
  char msg[FW_MSG_LEN];
  const double as[3] = {0.7, 1.0, 2.5};
  for (int i = 0; i < 3; i++) {
    double a = as[i], L, p;
    if (a <= d) continue;
    assert_int_equal(fw_general_load(gp, a, &L, msg), FW_OK);
    assert_close(L, fw_halfwidth_lhs(a, d) / M_PI, tol, 0);
    for (int j = 0; j <= 40; j++) {
      double x = a * (j < 40 ? j / 40.0 : 0.999);
      if (j == 7) x = d; /* the kink of f' */
      assert_int_equal(fw_general_pressure(gp, x, a, &p, msg), FW_OK);
      assert_close(p, fw_punch_pressure(x, a, d), tol,
                   tol * fw_punch_pressure(0, a, d));
    }
  }
  double a, load = fw_halfwidth_lhs(1.3, d) / M_PI;
  assert_int_equal(fw_general_halfwidth(gp, load, &a, msg), FW_OK);
  assert_close(a, 1.3, tol, 0);
}

static void test_punch_and_hertz_functions(void **state) {
  (void)state;
  const double ds[2] = {0.4, 0.0};
  for (int i = 0; i < 2; i++) {
    shape s = {0, 0, ds[i], 0, 0};
    fw_gprofile *gp = function_profile(&s);
    check_punch(gp, ds[i], FN_TOL);
    assert_true(gp->evals > 0);
    fw_gprofile_free(gp);
  }
}

static void test_punch_table(void **state) {
  (void)state;
  fw_gprofile *gp = fwt_punch_table(0.4, 4.0, 160); /* spacing 0.025, d a knot */
  check_punch(gp, 0.4, TABLE_TOL);
  fw_gprofile_free(gp);
}

static double power_load(double A, double k, double a) {
  return A * k * pow(a, k) * exp(gsl_sf_lngamma(0.5 * (k + 1)) -
                                 gsl_sf_lngamma(0.5 * k + 1)) /
         sqrt(M_PI);
}

typedef struct { fw_gprofile *gp; double a; } pres;

static double pressure_at(double x, void *par) {
  const pres *p = par;
  double v;
  char msg[FW_MSG_LEN];
  assert_int_equal(fw_general_pressure(p->gp, x, p->a, &v, msg), FW_OK);
  return v;
}

static void test_power_law(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  const double ks[4] = {1.5, 2.0, 3.0, 4.0};
  for (int i = 0; i < 4; i++) {
    shape s = {0.8, ks[i], 0, 0, 0};
    fw_gprofile *gp = function_profile(&s);
    double L, a;
    assert_int_equal(fw_general_load(gp, 1.7, &L, msg), FW_OK);
    assert_close(L, power_load(0.8, ks[i], 1.7), FN_TOL, 0);
    assert_int_equal(fw_general_halfwidth(gp, 0.3, &a, msg), FW_OK);
    assert_close(power_load(0.8, ks[i], a), 0.3, FN_TOL, 0);
    if (ks[i] == 4.0) {
      for (int j = 0; j < 20; j++) {
        double x = 1.7 * j / 20.0, p;
        assert_int_equal(fw_general_pressure(gp, x, 1.7, &p, msg), FW_OK);
        assert_close(p, 4 * 0.8 / M_PI * sqrt(1.7 * 1.7 - x * x) *
                            (0.5 * 1.7 * 1.7 + x * x),
                     FN_TOL, 0);
      }
    }
    if (ks[i] == 1.5) { /* the load condition, by qagp */
      pres p = {gp, 1.7};
      double br[3] = {-1.7, 0.0, 1.7}, err;
      qabs_scale = L;
      double load = quad(pressure_at, &p, br, 3, &err);
      qabs_scale = 0;
      assert_close(load, L, FN_TOL, 2 * err);
    }
    fw_gprofile_free(gp);
  }
}

/* A failing function is reported with x and the code, a negative slope as
 * such; the quadratures return the status, never NaN. */
static void test_function_failures(void **state) {
  (void)state;
  char msg[FW_MSG_LEN] = "";
  shape s = {0.5, 2.0, 0, 0, 0};
  fw_gprofile *gp = function_profile(&s);
  s.fail_at = 0.9;
  s.fail_rc = -3;
  double a, L;
  assert_int_equal(fw_general_halfwidth(gp, 0.5, &a, msg), FW_ERR_BAD_PARAM);
  assert_non_null(strstr(msg, "returned -3 at x = "));
  fw_gprofile_free(gp);
  s.fail_at = HUGE_VAL;
  s.A = -0.5; /* decreasing */
  gp = function_profile(&s);
  assert_int_equal(fw_general_load(gp, 1.0, &L, msg), FW_ERR_BAD_PARAM);
  assert_non_null(strstr(msg, "< 0: the profile must be non-decreasing"));
  fw_gprofile_free(gp);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_punch_and_hertz_functions),
      cmocka_unit_test(test_punch_table),
      cmocka_unit_test(test_power_law),
      cmocka_unit_test(test_function_failures),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
