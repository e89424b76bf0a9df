/* Physics from the outside, in SI units, against dimensional closed forms
 * and conservation laws written here (not the library's scaling):
 *   Hertz (d = 0), two bodies of the same material, E* = E / (2 (1 - nu^2)):
 *     a^2 = 4 P R / (pi E*), p(x, 0) = p0 sqrt(1 - x^2/a^2), p0 = 2 P/(pi a);
 *     Mindlin-Cattaneo c* / a = sqrt(1 - Q* / (mu P)), and at Q = Q*
 *     q(x, 0) = mu p0 [sqrt(1 - x^2/a^2) - (c/a) sqrt(1 - x^2/c^2)];
 *     the surface stress of these, sigma_xx = -p - 2 mu p0 [g(x/a) -
 *     (c/a) g(x/c)], g(u) = u for |u| <= 1, u - sgn(u) sqrt(u^2 - 1) beyond
 *     (Johnson, Contact Mechanics, 7.2);
 *   the flat punch with rounded edges (7.1): a(0) and c* solve
 *     a^2 arccos(d/a) - d sqrt(a^2 - d^2) = 2 P R / E*,
 *     c^2 arccos(d/c) - d sqrt(c^2 - d^2) = 2 (P - Q* / mu) R / E*;
 *   at every N: int p dx = P and int q dx = Q* over [-a, a] (a dense
 *     trapezoid rule of the getters, not their nodes); Coulomb |q| <= mu p
 *     everywhere, |q| = mu p in the slip zones c* <= |x| <= a.
 * Tolerances are the measured errors (printed) times about 3. */
#include "fw_verify.h"

#define PI 3.14159265358979323846

typedef struct {
  const char *what;
  double E, nu, R, d, P, Q, mu, Kw, gamma, kappa, kt;
} si_case;

static const si_case HERTZ = {"Hertz steel", 210e9, 0.3, 0.05, 0.0, 6e5,
                              1.8e5, 0.5, 5.5e-13, 0, 0, 0};
static const si_case PUNCH = {"punch steel", 210e9, 0.3, 0.05, 0.002, 6e5,
                              1.8e5, 0.5, 5.5e-13, 0, 0, 0};
/* a soft third body: kappa-bar = pi E* / (2 kappa) = 300, k_t-bar = 300 */
static const si_case PUNCH_LAYER = {"punch steel, third body", 210e9, 0.3,
                                    0.05, 0.002, 6e5, 1.8e5, 0.5, 5.5e-13,
                                    0.9, 6.04e8, 6.04e8};

static double estar(const si_case *s) { return s->E / (2 * (1 - s->nu * s->nu)); }

static fw_case *make(const si_case *s, int n) {
  fw_params *prm = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_SI, &prm), FW_OK);
  const fwv_kv kv[] = {{FW_E, s->E}, {FW_NU, s->nu}, {FW_R, s->R},
                       {FW_D, s->d}, {FW_P, s->P}, {FW_Q_STAR, s->Q},
                       {FW_MU, s->mu}, {FW_KW, s->Kw}, {FW_GAMMA, s->gamma},
                       {FW_NODES, n}, {FW_SCHEME, FW_SCHEME_BDF2}};
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
    assert_int_equal(fw_params_set(prm, kv[i].key, kv[i].value), FW_OK);
  if (s->gamma > 0) {
    assert_int_equal(fw_params_set(prm, FW_KAPPA, s->kappa), FW_OK);
    assert_int_equal(fw_params_set(prm, FW_KT, s->kt), FW_OK);
  }
  fw_case *c = NULL;
  assert_int_equal(fw_case_create(prm, &c), FW_OK);
  fw_params_destroy(prm);
  return c;
}

#define K 40000
static double X[K + 1], V[K + 1], U[K + 1];

static double g_of(double u) {
  return fabs(u) <= 1 ? u : u - copysign(sqrt(u * u - 1), u);
}

/* Hertz at N = 0 against the closed forms: the scalars to rounding, the
 * fields to the mesh error (n = 200, relative to p0 and mu p0, on
 * |x| <= 0.98 a away from the kinks at +-c* by 0.02 a, and sigma_xx also
 * on 1.02 a <= |x| <= 2 a). */
static void test_hertz_closed_forms(void **state) {
  (void)state;
  const si_case *s = &HERTZ;
  fw_case *c = make(s, 200);
  double Es = estar(s), a = sqrt(4 * s->P * s->R / (PI * Es));
  double p0 = 2 * s->P / (PI * a), cs = a * sqrt(1 - s->Q / (s->mu * s->P));
  assert_close(fwt_scalar(c, FW_SCALAR_A0), a, 8 * FW_EPS, 0);
  assert_close(fwt_scalar(c, FW_SCALAR_C_STAR), cs, 8 * FW_EPS, 0);
  double a_d = fwt_scalar(c, FW_SCALAR_A0_DISCRETE);
  print_message("Hertz n = 200: a0 discrete %.3g, max p %.3g (of p0)\n",
                a_d / a - 1, fwt_scalar(c, FW_SCALAR_P_MAX) / p0 - 1);
  /* measured 2.09e-5 and 2.14e-5 (a(0) converges at second order:
   * test_contact; it was 1.97e-4 with the first-order edge element) */
  assert_close(a_d, a, 6e-5, 0);
  assert_close(fwt_scalar(c, FW_SCALAR_P_MAX), p0, 6e-5, 0);
  for (int k = 0; k <= K; k++) X[k] = -2 * a + 4 * a * k / K;
  double ep = 0, eq = 0, es = 0, eso = 0;
  assert_int_equal(fw_get_pressure(c, K + 1, X, V), FW_OK);
  assert_int_equal(fw_get_shear(c, K + 1, X, U), FW_OK);
  for (int k = 0; k <= K; k++) {
    double x = X[k], u = fabs(x) / a;
    double p = u < 1 ? p0 * sqrt(1 - u * u) : 0;
    double q = u < 1 ? s->mu * p0 * sqrt(1 - u * u) : 0;
    if (fabs(x) < cs) q -= s->mu * p0 * (cs / a) * sqrt(1 - x * x / (cs * cs));
    if (u <= 0.98) {
      ep = fmax(ep, fabs(V[k] - p) / p0);
      if (fabs(fabs(x) - cs) > 0.02 * a)
        eq = fmax(eq, fabs(U[k] - q) / (s->mu * p0));
    }
  }
  assert_int_equal(fw_get_sigma_xx(c, K + 1, X, V), FW_OK);
  for (int k = 0; k <= K; k++) {
    double x = X[k], u = fabs(x) / a;
    double p = u < 1 ? p0 * sqrt(1 - u * u) : 0;
    double sg = -p - 2 * s->mu * p0 * (g_of(x / a) - cs / a * g_of(x / cs));
    double e = fabs(V[k] - sg) / p0;
    if (u <= 0.98 && fabs(fabs(x) - cs) > 0.02 * a) es = fmax(es, e);
    if (u >= 1.02) eso = fmax(eso, e);
  }
  print_message("Hertz n = 200, N = 0: p %.3g, q %.3g, sigma_xx %.3g inside, "
                "%.3g outside (of p0)\n", ep, eq, es, eso);
  /* measured 2.2e-4, 2.2e-4, 2.9e-4, 2.3e-5 */
  assert_true(ep <= 6e-4);
  assert_true(eq <= 6e-4);
  assert_true(es <= 9e-4);
  assert_true(eso <= 7e-5);
  fw_case_destroy(c);
}

/* The punch's a(0) and c* solve the dimensional half-width equations. */
static void test_punch_half_widths(void **state) {
  (void)state;
  const si_case *s = &PUNCH;
  fw_case *c = make(s, 200);
  double Es = estar(s), d = s->d;
  double a = fwt_scalar(c, FW_SCALAR_A0), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  double la = a * a * acos(d / a) - d * sqrt(a * a - d * d);
  double lc = cs * cs * acos(d / cs) - d * sqrt(cs * cs - d * d);
  double ra = 2 * s->P * s->R / Es, rc = 2 * (s->P - s->Q / s->mu) * s->R / Es;
  print_message("punch: a(0) equation %.3g, c* equation %.3g\n", la / ra - 1,
                lc / rc - 1);
  assert_close(la, ra, 16 * FW_EPS, 0);
  assert_close(lc, rc, 16 * FW_EPS, 0);
  fw_case_destroy(c);
}

/* int_{-a}^{a} of a field by the trapezoid rule on KS points per piece of
 * [-a, -c*, 0, c*, a], graded by 1 - cos towards both ends of every piece
 * (the places of the 1/sqrt peak at c* and the steep edge at a), not the
 * mesh; *diff is the change from KS/2 points (the rule's error, measured). */
#define KS 8000
static double graded_trapz(fw_case *c, fw_field f, double a, double cs,
                           int ks) {
  static double x[KS + 1], v[KS + 1];
  const double br[5] = {-a, -cs, 0, cs, a};
  double sum = 0;
  for (int piece = 0; piece < 4; piece++) {
    double lo = br[piece], hi = br[piece + 1];
    for (int k = 0; k <= ks; k++)
      x[k] = lo + (hi - lo) * 0.5 * (1 - cos(PI * k / ks));
    x[0] = lo;
    x[ks] = hi;
    assert_int_equal(fw_get_field(c, f, (size_t)ks + 1, x, v), FW_OK);
    sum += fwv_trapz((size_t)ks + 1, x, v);
  }
  return sum;
}

static double integral(fw_case *c, fw_field f, double a, double cs,
                       double *diff) {
  double r = graded_trapz(c, f, a, cs, KS);
  *diff = fabs(r - graded_trapz(c, f, a, cs, KS / 2));
  return r;
}

/* Load, tangential load and Coulomb along a run of fw_advance (n = 120). */
static void check_balance(const si_case *s) {
  fw_case *c = make(s, 120);
  const double Ns[] = {0, 1e2, 1e3, 1e4, 1e5};
  double worst[4] = {0, 0, 0, 0}, eq0 = 0;
  for (size_t j = 0; j < sizeof Ns / sizeof Ns[0]; j++) {
    if (Ns[j] > 0) assert_int_equal(fw_advance(c, Ns[j]), FW_OK);
    double a = fwt_scalar(c, FW_SCALAR_A), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
    double ep, eq;
    double P = integral(c, FW_FIELD_PRESSURE, a, cs, &ep);
    double Q = integral(c, FW_FIELD_SHEAR, a, cs, &eq);
    for (int k = 0; k <= K; k++) X[k] = -a + 2 * a * k / K;
    X[K] = a;
    assert_int_equal(fw_get_pressure(c, K + 1, X, V), FW_OK);
    assert_int_equal(fw_get_shear(c, K + 1, X, U), FW_OK);
    double pmax = 0, over = 0, slip = 0;
    for (int k = 0; k <= K; k++) pmax = fmax(pmax, V[k]);
    /* the getters clip the slip-zone undershoot of p (FW_SCALAR_P_MIN_RAW)
     * to 0, and q with it: Coulomb holds to rounding wherever p does */
    for (int k = 0; k <= K; k++) {
      double lim = s->mu * V[k];
      over = fmax(over, (fabs(U[k]) - lim) / (s->mu * pmax));
      if (fabs(X[k]) >= cs)
        slip = fmax(slip, fabs(fabs(U[k]) - lim) / (s->mu * pmax));
    }
    /* the load to the quadrature's error (its measured change from half
     * the points) plus what fw_advance's Newton leaves: it stops at 1e-3
     * FW_RTOL = 1e-7 in the scaled pressure, and its chord steps on the
     * factors of an earlier step's Jacobian meet the load, linear in p,
     * only to that (at most 8e-7 of the scaled half-load 0.13; measured
     * 7.6e-9, Hertz at N = 1e3); the tangential load to
     * the mesh error of the interpolated q* (3.7) (test_mesh_convergence),
     * which does not change with N: measured 2.0e-4 (Hertz) and 2.6e-4
     * (punch) at n = 120, within 0.5 % of its value at N = 0 */
    if (j == 0) eq0 = fabs(Q / s->Q - 1);
    double e[4] = {fabs(P / s->P - 1) - 2 * ep / s->P - 8e-7,
                   fabs(Q / s->Q - 1) - 1.02 * eq0 - 3 * eq / s->Q, over,
                   slip};
    for (int i = 0; i < 4; i++) worst[i] = fmax(worst[i], e[i]);
    print_message("%s N = %g: int p %.3g (quadrature %.2g), int q %.3g "
                  "(%.2g), |q| - mu p %.3g, slip zones %.3g, p_min_raw %.3g "
                  "of max p\n", s->what, Ns[j], fabs(P / s->P - 1),
                  ep / s->P, fabs(Q / s->Q - 1), eq / s->Q, e[2], e[3],
                  fwt_scalar(c, FW_SCALAR_P_MIN_RAW) / pmax);
  }
  assert_true(worst[0] <= 0);
  assert_true(worst[1] <= 0);
  assert_true(worst[2] <= 8 * FW_EPS);
  assert_true(worst[3] <= 8 * FW_EPS);
  fw_case_destroy(c);
}

static void test_balance_hertz(void **state) { (void)state; check_balance(&HERTZ); }
static void test_balance_punch(void **state) { (void)state; check_balance(&PUNCH); }
static void test_balance_layer(void **state) { (void)state; check_balance(&PUNCH_LAYER); }

/* a(0) and the tangential load at N = 0 converge with n (n = 120, 240,
 * 480): measured ratios of successive errors 2.01, 2.01 (Hertz), 2.07,
 * 2.02 (punch) for a(0) (first order) and 4.0, 4.1 (Hertz), 6.6, 8.0
 * (punch) for int q dx; asserted >= 1.8 and >= 3.5. */
static void test_mesh_convergence(void **state) {
  (void)state;
  const si_case *cs[] = {&HERTZ, &PUNCH};
  for (int k = 0; k < 2; k++) {
    double ea[3], eq[3], diff;
    for (int j = 0; j < 3; j++) {
      fw_case *c = make(cs[k], 120 << j);
      double a = fwt_scalar(c, FW_SCALAR_A0_DISCRETE);
      ea[j] = fabs(a / fwt_scalar(c, FW_SCALAR_A0) - 1);
      eq[j] = fabs(integral(c, FW_FIELD_SHEAR, a,
                            fwt_scalar(c, FW_SCALAR_C_STAR), &diff) /
                       cs[k]->Q - 1);
      assert_true(diff < 0.05 * eq[j] * cs[k]->Q);
      fw_case_destroy(c);
    }
    print_message("%s: a(0) errors %.3g %.3g %.3g, int q errors %.3g %.3g "
                  "%.3g\n", cs[k]->what, ea[0], ea[1], ea[2], eq[0], eq[1],
                  eq[2]);
    for (int j = 0; j < 2; j++) {
      assert_true(ea[j] / ea[j + 1] >= 1.8);
      assert_true(eq[j] / eq[j + 1] >= 3.5);
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hertz_closed_forms),
      cmocka_unit_test(test_punch_half_widths),
      cmocka_unit_test(test_mesh_convergence),
      cmocka_unit_test(test_balance_hertz),
      cmocka_unit_test(test_balance_punch),
      cmocka_unit_test(test_balance_layer),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
