/* Unit tests of stress.c: the surface stress (4.10) in dimensionless form
 * (C7): sigma-bar(x) = -p-bar(x) + mu (2/pi) PV int_{-a}^{a} q-bar(t)/(t - x)
 * dt, for piecewise-linear p, q on nodes t[0..m] (value 0 at t[m] = a),
 * extended evenly, on the whole line.
 *
 * Checked against (i) direct GSL quadrature of (4.10) (principal value by
 * qawc on a window, or the symmetric form at a node), and (ii) the closed
 * form of the Hilbert transform of the Hertz-like q = sqrt(a^2 - t^2)
 * (Johnson, Contact Mechanics, eq. 2.44 ff.):
 *   PV int_{-a}^{a} sqrt(a^2-t^2)/(t - x) dt = -pi x               |x| < a
 *                                            = -pi (x - sgn x sqrt(x^2-a^2))
 * to which sigma for the interpolated q converges at second order on a mesh
 * graded towards the ends. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"

/* ------------------------------------------------------------ helpers */

#define M1 7
static const double T1[M1 + 1] = {0.0, 0.11, 0.27, 0.4, 0.52, 0.71, 0.88, 1.0};
static const double P1[M1] = {1.0, 0.97, 0.9, 0.86, 0.7, 0.45, 0.3};
static const double Q1[M1] = {0.2, 0.25, 0.31, 0.5, 0.62, 0.4, 0.3};

/* (4.10) by quadrature for nonuniform piecewise-linear p, q: x at a node
 * (a kink of q), between nodes, at 0, near and at the edge, outside on both
 * sides, negative inside; at the paper's size (a ~ 5e-3, p ~ 1e-3) and O(1),
 * mu = 0.35. Tolerance: mu (2/pi) 2 abserr plus the rounding of the exact
 * sum (4 eps sum_k |D_k| (|phi(x - t_k)| + |phi(x + t_k)|), D_k the slope
 * jumps of q) and of the interpolation of p (4 eps max p). */
static void test_sigma_against_quadrature(void **state) {
  (void)state;
  const double scales[2] = {1.0, 5.000570483361561e-3};
  const double mu = 0.35;
  for (int sc = 0; sc < 2; sc++) {
    double L = scales[sc], t[M1 + 1], p[M1], q[M1];
    for (int k = 0; k <= M1; k++) t[k] = L * T1[k];
    for (int k = 0; k < M1; k++) {
      p[k] = 0.2 * L * P1[k];
      q[k] = 0.2 * L * Q1[k];
    }
    double br[2 * M1 + 1];
    int n = 0;
    for (int k = M1; k >= 1; k--) br[n++] = -t[k];
    for (int k = 0; k <= M1; k++) br[n++] = t[k];
    pwlin pp = {M1, t, p}, qq = {M1, t, q};
    qabs_scale = 0.2 * L;
    const double xs[] = {0.4 * L,  0.45 * L, 0.0,       0.05 * L, 0.99 * L,
                         1.0 * L,  -1.0 * L, 1.2 * L,   -1.7 * L, -0.6 * L,
                         -0.27 * L, 6.0 * L};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i], err;
      double H = pv(pwlin_value, &qq, br, n, x, &err);
      double want = -pwlin_value(x, &pp) + mu * (2 / M_PI) * H;
      double B = 0, sp = 0;
      for (int k = 0; k <= M1; k++) {
        double vk = k < M1 ? q[k] : 0, vk1 = k + 1 < M1 ? q[k + 1] : 0;
        double s = k < M1 ? (vk1 - vk) / (t[k + 1] - t[k]) : 0;
        B += 4 * FW_EPS * fabs(sp - s) *
             (fabs(fw_kernel_phi(x - t[k])) + fabs(fw_kernel_phi(x + t[k])));
        sp = s;
      }
      double got = fw_stress_sigma_xx(M1, t, p, q, mu, x);
      assert_close(got, want, 0,
                   mu * (2 / M_PI) * (2 * err + B) + 4 * FW_EPS * 0.2 * L);
      /* outside the contact there is no pressure term */
      if (fabs(x) >= t[M1])
        assert_close(got, mu * (2 / M_PI) * H, 0, mu * (2 / M_PI) * (2 * err + B));
    }
    /* mu = 0: sigma = -p (the linear interpolant), 2 eps */
    assert_close(fw_stress_sigma_xx(M1, t, p, q, 0.0, 0.45 * L),
                 -pwlin_value(0.45 * L, &pp), 2 * FW_EPS, 0);
    qabs_scale = 0.0;
  }
}

/* Hertz-like data: p = sqrt(a^2-t^2)/pi, q = sqrt(a^2-t^2) interpolated on
 * nodes t_k = a (1 - cos(pi k/m))/2 (graded towards both ends, the spacing
 * the library's mesh uses in the slip zone). Closed form
 *   sigma = -sqrt(a^2-x^2)/pi - 2 mu x                    |x| < a,
 *         = -2 mu (x - sgn(x) sqrt(x^2 - a^2))            |x| > a.
 * Evaluated at nodes common to all meshes (x = t_j of the coarsest, so the
 * pressure term is exact and x sits at the same place relative to the
 * elements on every mesh) and outside. The interpolation error of q is
 * O(h^2) in the interior and O(h^{3/2}) only on elements of size O(h^2)
 * near the ends, so the error is O(h^2): the observed order between m and
 * 2m must lie in [1.8, 2.3] (measured: 2.00 to 2.05 for m >= 64). For
 * contrast, on a uniform mesh the square-root ends limit the order to 1.5:
 * on the element k elements from an end the interpolation error of
 * sqrt(a - t) is ~ h^{1/2} k^{-3/2}, of one sign (the interpolant of a
 * concave function lies below it), and h times the sum over k is C h^{3/2}
 * (measured 1.50): asserted in [1.4, 1.6]. Between nodes the pointwise error has
 * an oscillating O(h^2 ln h) part and the order between two meshes is
 * erratic, which is why nested nodes are used. */
static double hertz_sigma_error(int m, int graded, double a, double mu,
                                double x) {
  double *t = malloc((size_t)(m + 1) * sizeof *t);
  double *p = malloc((size_t)m * sizeof *p), *q = malloc((size_t)m * sizeof *q);
  assert_non_null(t);
  assert_non_null(p);
  assert_non_null(q);
  for (int k = 0; k <= m; k++)
    t[k] = graded ? 0.5 * a * (1 - cos(M_PI * k / m)) : a * k / m;
  t[m] = a;
  for (int k = 0; k < m; k++) {
    q[k] = sqrt((a - t[k]) * (a + t[k]));
    p[k] = q[k] / M_PI;
  }
  double s = fw_stress_sigma_xx(m, t, p, q, mu, x);
  double ax = fabs(x);
  double want = ax < a ? -sqrt((a - ax) * (a + ax)) / M_PI - 2 * mu * x
                       : -2 * mu * (x - (x > 0 ? 1 : -1) * sqrt((ax - a) * (ax + a)));
  free(t);
  free(p);
  free(q);
  return s - want;
}

static void test_sigma_hertz_second_order(void **state) {
  (void)state;
  const double as[2] = {1.0, 3.55e-3};
  const double mu = 0.5;
  const int m0 = 16;
  for (int ia = 0; ia < 2; ia++) {
    double a = as[ia];
    /* nested coarse nodes j/m0 and points outside */
    const int js[] = {2, 5, 8, 11, 13};
    double xs[8];
    int nx = 0;
    for (int i = 0; i < 5; i++) {
      double xi = 0.5 * a * (1 - cos(M_PI * js[i] / m0));
      xs[nx++] = i % 2 ? -xi : xi;
    }
    xs[nx++] = 1.5 * a;
    xs[nx++] = -2.0 * a;
    xs[nx++] = 1.1 * a;
    for (int i = 0; i < nx; i++) {
      double e1 = hertz_sigma_error(64, 1, a, mu, xs[i]);
      double e2 = hertz_sigma_error(128, 1, a, mu, xs[i]);
      double e3 = hertz_sigma_error(256, 1, a, mu, xs[i]);
      double o1 = log2(fabs(e1 / e2)), o2 = log2(fabs(e2 / e3));
      assert_true(o1 > 1.8 && o1 < 2.3);
      assert_true(o2 > 1.8 && o2 < 2.3);
      /* and the error is small in absolute terms: < 1e-4 of the stress scale
       * 2 mu a at m = 256 */
      assert_true(fabs(e3) < 1e-4 * 2 * mu * a);
    }
    /* uniform mesh: order 1.5 (the square-root end) */
    for (int i = 0; i < 3; i++) {
      double x = a * (i + 1) / 4.0 * (i == 1 ? -1 : 1);
      double e1 = hertz_sigma_error(128, 0, a, mu, x);
      double e2 = hertz_sigma_error(256, 0, a, mu, x);
      double o = log2(fabs(e1 / e2));
      assert_true(o > 1.4 && o < 1.6);
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sigma_against_quadrature),
      cmocka_unit_test(test_sigma_hertz_second_order),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
