/* Unit tests of the critical-distance averages (fw_fatigue_critical_distance)
 * and the singularity strengths (fw_get_singularity_strengths), and of
 * which fatigue outputs converge with the mesh.
 *
 * Independent references:
 *  - the point method against fw_fatigue_parameters at the shifted point;
 *    the line method against the trapezoid rule on 1000 steps of
 *    fw_fatigue_parameters along the line, at a hot spot below the
 *    surface where the field is smooth;
 *  - the strengths against the closed-form asymptotic fields of
 *    fw_get_asymptotic_field next to +-c*: sqrt(c*^2 - x^2) p_inf -> K_p,
 *    sqrt(c*^2 - x^2) q_inf = K_q, sqrt(x^2 - c*^2) sigma_inf = -K_sigma
 *    sign(x), and K_p = Q* / (pi mu) in SI;
 *  - convergence in n (100, 200, 400) at the trailing stick-zone edge
 *    (-c*, 0) of the paper's case at N = 1e6, after the running-in: the
 *    raw parameters there grow without bound (the 1/sqrt singularity: SWT
 *    and Fatemi-Socie like 1/h, Findley like 1/sqrt(h)), the point method
 *    converges (successive differences fall), the line method converges
 *    for Findley (linear in the 1/sqrt stress: an integrable singularity) but not for SWT and Fatemi-Socie (products of
 *    two 1/sqrt fields: 1/r, whose line average diverges like ln(1/h)). */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define MU 0.5
#define NU 0.3
#define M 11
static const fw_fatigue_constants K = {
    FW_FATIGUE_SWT | FW_FATIGUE_FINDLEY | FW_FATIGUE_FATEMI_SOCIE, NU, 0.3,
    0.5, 1e-3};

static fw_case *make(int n, double N) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0.0, n, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  if (N > 0) assert_int_equal(fw_advance(c, N), FW_OK);
  return c;
}

/* The line average of criterion q by the trapezoid rule on n + 1 points. */
static double trapezoid(fw_case *c, double x0, double z0, double dx,
                        double dz, double L, int n, int q) {
  double *x = malloc((size_t)(n + 1) * sizeof *x), *z = malloc((size_t)(n + 1) * sizeof *z);
  double *o = malloc(6 * (size_t)(n + 1) * sizeof *o), sum = 0;
  for (int i = 0; i <= n; i++) {
    x[i] = x0 + 2 * L * i / n * dx;
    z[i] = z0 + 2 * L * i / n * dz;
  }
  assert_int_equal(fw_fatigue_parameters(c, &K, M, (size_t)n + 1, x, z, o), FW_OK);
  for (int i = 0; i <= n; i++) sum += (i == 0 || i == n ? 0.5 : 1.0) * o[6 * i + 2 * q];
  free(x);
  free(z);
  free(o);
  return sum / n;
}

static void test_point_and_line(void **state) {
  (void)state;
  fw_case *c = make(100, 3e3);
  double a = fwt_scalar(c, FW_SCALAR_A), L = 0.05 * a, beta = 60;
  double x = -0.8 * a, z = 0.1 * a, out[6], ref[6];
  double dx = cos(beta * M_PI / 180), dz = sin(beta * M_PI / 180);
  assert_int_equal(fw_fatigue_critical_distance(c, &K, M, L, beta, 1, &x, &z,
                                                out), FW_OK);
  double xp = x + 0.5 * L * dx, zp = z + 0.5 * L * dz;
  assert_int_equal(fw_fatigue_parameters(c, &K, M, 1, &xp, &zp, ref), FW_OK);
  for (int q = 0; q < 3; q++) {
    assert_close(out[q], ref[2 * q], 0, 0);
    /* the trapezoid rule on 500 and 1000 steps: the difference bounds its
     * error (the parameters, maxima over planes, have kinks along s) */
    double t1 = trapezoid(c, x, z, dx, dz, L, 500, q);
    double t2 = trapezoid(c, x, z, dx, dz, L, 1000, q);
    assert_close(out[3 + q], t2, 1e-9, 4 * fabs(t2 - t1));
  }
  double bad = 0;
  assert_int_equal(fw_fatigue_critical_distance(c, &K, M, -1, 90, 1, &x, &z,
                                                &bad), FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(c), "L = -1"));
  assert_int_equal(fw_fatigue_critical_distance(c, &K, M, L, 270, 1, &x, &z,
                                                &bad), FW_ERR_BAD_ARGUMENT);
  fw_case_destroy(c);
}

static void test_strengths(void **state) {
  (void)state;
  fw_case *c = make(100, 0);
  double Kp, Kq, Ks, cs = fwt_scalar(c, FW_SCALAR_C_STAR), p, q, s;
  assert_int_equal(fw_get_singularity_strengths(c, &Kp, &Kq, &Ks), FW_OK);
  double xi = cs * (1 - 1e-8), xo = -cs * (1 + 1e-8);
  assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, 1, &xi, &p), FW_OK);
  assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SHEAR, 1, &xi, &q), FW_OK);
  assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SIGMA_XX, 1, &xo, &s), FW_OK);
  double ri = sqrt((cs - xi) * (cs + xi)), ro = sqrt((-xo - cs) * (cs - xo));
  /* 1e-8 c* from c*: the rounding of c* - x costs 1e-8 relative; the
   * bounded part of p_inf adds pi(x, c*) ri ~ 2e-8 p0 c* there */
  assert_close(p * ri, Kp, 1e-6, 0);
  assert_close(q * ri, Kq, 1e-6, 0);
  assert_close(s * ro, Ks, 1e-6, 0);
  fw_case_destroy(c);
  /* SI: K_p = Q* / (pi mu) */
  fw_params *prm = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_SI, &prm), FW_OK);
  const struct { fw_param k; double v; } si[] = {
      {FW_E, 210e9}, {FW_NU, 0.3}, {FW_R, 0.05}, {FW_D, 0.002}, {FW_P, 6e5},
      {FW_Q_STAR, 1.8e5}, {FW_MU, 0.5}, {FW_KW, 5.5e-13}, {FW_GAMMA, 0},
      {FW_NODES, 60}};
  for (size_t i = 0; i < sizeof si / sizeof *si; i++)
    assert_int_equal(fw_params_set(prm, si[i].k, si[i].v), FW_OK);
  fw_case *d = fwt_case_of(prm);
  assert_non_null(d);
  assert_int_equal(fw_get_singularity_strengths(d, &Kp, &Kq, &Ks), FW_OK);
  assert_close(Kp, 1.8e5 / (M_PI * 0.5), 1e-13, 0);
  assert_close(Kq, 1.8e5 / M_PI, 1e-13, 0);
  assert_close(Ks, 2 * 1.8e5 / M_PI, 1e-13, 0);
  fw_case_destroy(d);
}

/* The parameters at (-c*, 0) at N = 1e6: raw, point method, line method. */
static void at_edge(int n, double raw[3], double pt[3], double ln[3]) {
  fw_case *c = make(n, 1e6);
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), x = -cs, z = 0, o[6], cd[6];
  assert_int_equal(fw_fatigue_parameters(c, &K, M, 1, &x, &z, o), FW_OK);
  assert_int_equal(fw_fatigue_critical_distance(c, &K, M, 0.02 * cs, 90, 1,
                                                &x, &z, cd), FW_OK);
  for (int q = 0; q < 3; q++) {
    raw[q] = o[2 * q];
    pt[q] = cd[q];
    ln[q] = cd[3 + q];
  }
  fw_case_destroy(c);
}

static void test_convergence(void **state) {
  (void)state;
  double r[3][3], p[3][3], l[3][3];
  for (int k = 0; k < 3; k++) at_edge(100 << k, r[k], p[k], l[k]);
  for (int q = 0; q < 3; q++) {
    print_message("criterion %d at -c*: raw %.4g %.4g %.4g, point %.6g %.6g "
                  "%.6g, line %.6g %.6g %.6g (n = 100, 200, 400)\n", q,
                  r[0][q], r[1][q], r[2][q], p[0][q], p[1][q], p[2][q],
                  l[0][q], l[1][q], l[2][q]);
    /* the raw value does not converge: its change grows with each doubling
     * (Findley and Fatemi-Socie grow by 1.4x to 2.3x per doubling; SWT at
     * the singular point itself changes even its sign with the last digits
     * of the state: 5.6e-6, +-2.5e-5, 7.0e-5 measured) */
    double e1 = fabs(r[1][q] - r[0][q]), e2 = fabs(r[2][q] - r[1][q]);
    assert_true(e2 > 1.4 * e1);
    /* the point method converges: differences fall, and are small */
    double d1 = fabs(p[1][q] - p[0][q]), d2 = fabs(p[2][q] - p[1][q]);
    assert_true(d2 < d1 && d2 < 0.01 * fabs(p[2][q]));
  }
  /* the line method: Findley converges (order about 1/2: measured steps
   * 2.0e-5, 1.1e-5); SWT and Fatemi-Socie grow like ln(1/h) (about equal
   * steps per doubling) */
  double d1 = fabs(l[1][1] - l[0][1]), d2 = fabs(l[2][1] - l[1][1]);
  assert_true(d2 < 0.6 * d1);
  for (int q = 0; q < 3; q += 2) {
    double s1 = l[1][q] - l[0][q], s2 = l[2][q] - l[1][q];
    assert_true(s1 > 0 && s2 > 0.7 * s1);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_point_and_line),
      cmocka_unit_test(test_strengths),
      cmocka_unit_test(test_convergence),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
