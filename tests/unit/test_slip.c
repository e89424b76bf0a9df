/* Unit tests of slip.c: the slip amplitude (6.4) with the shear (6.5) at
 * Q = Q*, through the public getters.
 *
 * Independent references:
 *  - the stick zone: s = 0 for |x| <= c* and no wear there (section 3);
 *  - the Hertz initial slip in closed form (the known Hertz result, units of
 *    C3), for c* <= x <= a(0):
 *      s(x, 0) = [x sqrt(x^2 - c^2) - c^2 ln((x + sqrt(x^2 - c^2))/c)] / 2;
 *  - for the punch (d > 0) the same construction in closed form: (6.4) at
 *    N = 0 with q = pi-bar(., a0) - pi-bar(., c*) is
 *      s(x, 0) = f(x) - f(c*) - [H(x; c*) - H(c*; c*)],
 *    f the profile (7.1) and H the antiderivative of the outer Hilbert
 *    transform of pi-bar(., c*) (profile.c, checked against quadrature in
 *    test_profile.c); for d = 0 it reduces to the Hertz form above (checked
 *    here to 1e-14);
 *  - slip.c's integral part from the residual's K p and the case's K q*
 *    against the plain product K (p - q*) on the same matrix;
 *  - the equilibrium (2.1) at Q = Q*: int_{-a}^{a} q dx = Q*, dimensionless
 *    int_0^a q-bar dx = (P-bar - Q-bar)/2, by the trapezoid rule on the
 *    case's nodes (exact for the piecewise-linear q). */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define CAP 8192
static double xb[CAP], vb[CAP];

static fw_case *make(double Q, double d, int n, int scheme) {
  fw_params *p = fwt_paper_params(Q, 0, n, scheme);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_D_BAR, d), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

static double slip_hertz(double x, double c) {
  if (x <= c) return 0.0;
  double r = sqrt((x - c) * (x + c));
  return 0.5 * (x * r - c * c * log((x + r) / c));
}

static double slip_punch(double x, double c, double d) {
  return fw_profile_f(x, d) - fw_profile_f(c, d) -
         (fw_punch_outer_H(x, c, d) - fw_punch_outer_H(c, c, d));
}

/* A case after a long run: the paper's case with Q_bar = 0.788e-6 (the mesh
 * at n = 100 runs through with BDF2 blocks), N = 1e6. */
static fw_case *long_run(double gamma) {
  fw_case *c = fwt_paper_case(FWT_Q_BAR_LO, gamma, 100, FW_SCHEME_BDF2);
  assert_non_null(c);
  assert_int_equal(fwt_run_blocks(c, 1e6, 0.02, 8, NULL, NULL, NULL), FW_OK);
  return c;
}

/* ------------------------------------------------------------ stick zone */

/* Points of the open stick zone (-c*, c*): a grid, the nodes of the case
 * below c*, and +-c* (1 - 1e-12) (x = +-c* itself, and the doubles next to
 * it, are the business of test_slip_zero_at_c_star). Returns their number. */
static size_t stick_points(fw_case *c, double *x, size_t cap) {
  double cs;
  assert_int_equal(fw_get_stick_half_width(c, &cs), FW_OK);
  size_t k = 0, nn = 0;
  for (int i = -200; i <= 200; i++) x[k++] = cs * i / 201.0;
  x[k++] = cs * (1 - 1e-12);
  x[k++] = -cs * (1 - 1e-12);
  assert_int_equal(fw_get_nodes(c, cap - k, x + k, &nn), FW_OK);
  size_t end = k + nn;
  for (size_t j = k; j < end; j++)
    if (x[j] < cs) x[k++] = x[j];
  return k;
}

static void all_zero(const double *v, const double *x, size_t n,
                     const char *what) {
  for (size_t i = 0; i < n; i++) {
    if (v[i] != 0.0) print_error("%s(%.17g) = %.3g, want 0\n", what, x[i], v[i]);
    assert_true(v[i] == 0.0);
  }
}

/* s = 0 exactly inside the stick zone, at N = 0 and after 1e6 cycles
 * (gamma = 0 and 0.5, punch and Hertz at N = 0). Exact: the getter returns 0
 * there by definition of the stick zone; no tolerance. */
static void test_slip_zero_inside_stick_zone(void **state) {
  (void)state;
  const double ds[2] = {FWT_D_BAR, 0.0}, Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO};
  for (int id = 0; id < 2; id++)
    for (int iq = 0; iq < 2; iq++) {
      fw_case *c = make(Qs[iq], ds[id], 60, FW_SCHEME_TRAPEZOID);
      size_t n = stick_points(c, xb, CAP);
      assert_int_equal(fw_get_slip(c, n, xb, vb), FW_OK);
      all_zero(vb, xb, n, "slip(N=0)");
      fw_case_destroy(c);
    }
  for (int g = 0; g < 2; g++) {
    fw_case *c = long_run(0.5 * g);
    size_t n = stick_points(c, xb, CAP);
    assert_int_equal(fw_get_slip(c, n, xb, vb), FW_OK);
    all_zero(vb, xb, n, "slip(N=1e6)");
    fw_case_destroy(c);
  }
}

/* s = 0 exactly at x = +-c*, the value fw_get_stick_half_width reports
 * (slip.c: the kernel of (6.4) minus its row at c*, "so s(c*) = 0 exactly"),
 * at N = 0 for 40 loads Q_bar = k P_bar/41, d = 0.002 and d = 0.
 * (Found: the stick-zone test used to be made after scaling x, one ulp off
 * in 7 of the 75 cases, e.g. s = 8.8e-23 instead of 0; case_results.c decides
 * in the caller's units.) */
static void test_slip_zero_at_c_star(void **state) {
  (void)state;
  int tried = 0, missed = 0;
  double first_Q = 0, first_s = 0;
  for (int k = 1; k <= 40; k++)
    for (int id = 0; id < 2; id++) {
      double Q = FWT_P_BAR * k / 41.0;
      fw_params *p = fwt_paper_params(Q, 0, 60, FW_SCHEME_TRAPEZOID);
      assert_non_null(p);
      assert_int_equal(fw_params_set(p, FW_D_BAR, id ? 0.0 : FWT_D_BAR), FW_OK);
      fw_case *c = NULL;
      int st = fw_case_create(p, &c);
      fw_params_destroy(p);
      if (st == FW_ERR_MESH) continue; /* slip zone thinner than the mesh */
      assert_int_equal(st, FW_OK);
      tried++;
      double cs, x[2], s[2];
      assert_int_equal(fw_get_stick_half_width(c, &cs), FW_OK);
      x[0] = cs;
      x[1] = -cs;
      assert_int_equal(fw_get_slip(c, 2, x, s), FW_OK);
      if (s[0] != 0 || s[1] != 0) {
        if (!missed) first_Q = Q, first_s = s[0] != 0 ? s[0] : s[1];
        missed++;
      }
      fw_case_destroy(c);
    }
  print_message("slip != 0 at the reported +-c* in %d of %d cases\n", missed,
                tried);
  if (missed)
    print_error("first: Q_bar = %.6g, s(c*) = %.3g\n", first_Q, first_s);
  assert_true(tried > 60);
  assert_int_equal(missed, 0);
}

/* No wear in the stick zone after 1e6 cycles: w = 0 exactly for |x| < c*
 * (gamma = 0 and 0.5), while the slip zones did wear. */
static void test_wear_zero_in_stick_zone(void **state) {
  (void)state;
  for (int g = 0; g < 2; g++) {
    fw_case *c = long_run(0.5 * g);
    size_t n = stick_points(c, xb, CAP);
    assert_int_equal(fw_get_wear(c, n, xb, vb), FW_OK);
    all_zero(vb, xb, n, "wear(N=1e6)");
    double W;
    assert_int_equal(fw_get_wear_volume(c, &W), FW_OK);
    assert_true(W > 0);
    fw_case_destroy(c);
  }
}

/* ------------------------------------------------------------ N = 0 slip */

#define NMESH 4
static const int MESHES[NMESH] = {50, 100, 200, 400};
#define NS 401

/* Largest |s - s_exact| on NS points of [c*, a0], relative to max s_exact;
 * a0 the closed form's, or the discrete one where that is less (a fine
 * mesh's a(0) can fall short of the closed form's by rounding, 3e-13 of
 * it for Q* / (mu P) = 1e-4 at n = 1600, and s there is 0: outside). */
static double slip0_error(double Q, double d, int n) {
  fw_case *c = make(Q, d, n, FW_SCHEME_TRAPEZOID);
  double a0, a0d, cs, x[NS], s[NS], e = 0, smax = 0;
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &a0), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0_DISCRETE, &a0d), FW_OK);
  assert_int_equal(fw_get_stick_half_width(c, &cs), FW_OK);
  a0 = fmin(a0, a0d);
  for (int i = 0; i < NS; i++) x[i] = cs + (a0 - cs) * i / (NS - 1.0);
  assert_int_equal(fw_get_slip(c, NS, x, s), FW_OK);
  for (int i = 0; i < NS; i++) {
    double ref = d == 0 ? slip_hertz(x[i], cs) : slip_punch(x[i], cs, d);
    e = fmax(e, fabs(s[i] - ref));
    smax = fmax(smax, fabs(ref));
  }
  fw_case_destroy(c);
  return e / smax;
}

static void check_second_order(const char *what, const int *ns,
                               const double *e, const double *meas) {
  print_message("%s:", what);
  for (int k = 0; k < NMESH; k++) print_message(" n=%d %.3e", ns[k], e[k]);
  print_message("  orders");
  for (int k = 0; k + 1 < NMESH; k++)
    print_message(" %.2f", fwt_order(e[k], e[k + 1], 2.0));
  print_message("\n");
  for (int k = 0; k < NMESH; k++) assert_true(e[k] <= 1.5 * meas[k]);
  for (int k = 0; k + 1 < NMESH; k++) {
    double q = fwt_order(e[k], e[k + 1], 2.0);
    assert_true(q >= 1.6 && q <= 2.4);
  }
}

/* The two closed forms agree for d = 0 (a check of the references). */
static void test_slip_references_agree(void **state) {
  (void)state;
  const double cs[3] = {sqrt(2 * FWT_Q_BAR_HI), sqrt(2 * FWT_Q_BAR_LO), 1.0};
  for (int k = 0; k < 3; k++)
    for (int i = 0; i <= 100; i++) {
      double x = cs[k] * (1.0 + 0.6 * i / 100.0);
      double h = slip_hertz(x, cs[k]);
      assert_close(slip_punch(x, cs[k], 0.0), h, 0,
                   1e-14 * slip_hertz(1.6 * cs[k], cs[k]));
    }
}

/* The Hertz initial slip (d = 0) against the closed form, second order in
 * the mesh (the known Hertz result). Measured errors (of max s) on [c*, a0]
 * at n = 50, 100, 200, 400: Q_bar = 0.31e-5: 3.19e-3, 8.64e-4, 2.25e-4,
 * 5.70e-5 (orders 1.88, 1.94, 1.98); Q_bar = 0.788e-6: 4.92e-3, 1.12e-3,
 * 2.68e-4, 6.63e-5 (orders 2.13, 2.07, 2.02).
 * Asserted: each error below 1.5 x measured, orders in [1.6, 2.4] (second
 * order; the first pair is pre-asymptotic). */
static void test_hertz_initial_slip(void **state) {
  (void)state;
  const double meas_hi[NMESH] = {3.19e-3, 8.64e-4, 2.25e-4, 5.70e-5};
  const double meas_lo[NMESH] = {4.92e-3, 1.12e-3, 2.68e-4, 6.63e-5};
  double e[NMESH];
  for (int k = 0; k < NMESH; k++) e[k] = slip0_error(FWT_Q_BAR_HI, 0.0, MESHES[k]);
  check_second_order("Hertz s(x,0), Q_bar = 0.31e-5", MESHES, e, meas_hi);
  for (int k = 0; k < NMESH; k++) e[k] = slip0_error(FWT_Q_BAR_LO, 0.0, MESHES[k]);
  check_second_order("Hertz s(x,0), Q_bar = 0.788e-6", MESHES, e, meas_lo);
}

/* The punch's initial slip (d = 0.002) against its closed form, also second
 * order: measured 4.11e-3, 1.09e-3, 2.76e-4, 7.10e-5 (Q_bar = 0.31e-5) and
 * 4.43e-3, 1.13e-3, 2.51e-4, 5.98e-5 (0.788e-6). Same assertions. */
static void test_punch_initial_slip(void **state) {
  (void)state;
  const double meas_hi[NMESH] = {4.11e-3, 1.09e-3, 2.76e-4, 7.10e-5};
  const double meas_lo[NMESH] = {4.43e-3, 1.13e-3, 2.51e-4, 5.98e-5};
  double e[NMESH];
  for (int k = 0; k < NMESH; k++)
    e[k] = slip0_error(FWT_Q_BAR_HI, FWT_D_BAR, MESHES[k]);
  check_second_order("punch s(x,0), Q_bar = 0.31e-5", MESHES, e, meas_hi);
  for (int k = 0; k < NMESH; k++)
    e[k] = slip0_error(FWT_Q_BAR_LO, FWT_D_BAR, MESHES[k]);
  check_second_order("punch s(x,0), Q_bar = 0.788e-6", MESHES, e, meas_lo);
}

/* A thin slip zone, Q* / (mu P) = 1e-3 (a(0) - c* = 5e-4 a(0) for Hertz,
 * 3.4e-4 for the punch): the initial slip against its closed form, second
 * order in the mesh like the paper's cases (the slip zone gets n / 8
 * elements, the stick side is graded towards c* to match it: mesh.c).
 * Measured at n = 200, 400, 800, 1600: Hertz 5.65e-3, 1.47e-3, 3.61e-4,
 * 8.51e-5 (orders 1.94, 2.02, 2.08); punch 1.07e-2, 2.74e-3, 6.95e-4,
 * 1.76e-4 (1.97, 1.98, 1.98); with the plain sine on the stick side they
 * were 4.4x and 4.3x larger at n = 200 (2.48e-2, 4.63e-2). Same assertions
 * as above. (Before the slip zone got its minimum of elements these cases
 * were refused at every n.) */
/* The initial slip of Q* / (mu P) = ratio at n = 200 to 1600, Hertz and
 * the punch, second order and within 1.5 times meas. */
static void thin_initial_slip(double ratio, const char *const what[2],
                              const double meas[2][NMESH]) {
  const int ns[NMESH] = {200, 400, 800, 1600};
  const double ds[2] = {0.0, FWT_D_BAR};
  for (int id = 0; id < 2; id++) {
    double e[NMESH];
    for (int k = 0; k < NMESH; k++)
      e[k] = slip0_error((1 - ratio) * FWT_P_BAR, ds[id], ns[k]);
    check_second_order(what[id], ns, e, meas[id]);
  }
}

static void test_thin_slip_zone_initial_slip(void **state) {
  (void)state;
  const double meas[2][NMESH] = {{5.65e-3, 1.47e-3, 3.61e-4, 8.51e-5},
                                 {1.07e-2, 2.74e-3, 6.95e-4, 1.76e-4}};
  const char *const what[2] = {"thin slip zone, Hertz s(x,0)",
                               "thin slip zone, punch s(x,0)"};
  thin_initial_slip(1e-3, what, meas);
}

/* The thinnest slip zone accepted, Q* / (mu P) = 1e-4 (a(0) - c* = 5e-5
 * a(0) for Hertz, 3.4e-5 for the punch), at the default n = 200 and up:
 * its stick side's last element graded to 2/3 of the slip zone (mesh.c;
 * before, n = 200 was refused, the punch up to 291 nodes, Hertz up to
 * 209), the finer meshes plain. Measured at n = 200, 400, 800, 1600:
 * Hertz 2.56e-2, 6.45e-3, 1.62e-3, 4.04e-4 (orders 1.99, 2.00, 2.00);
 * punch 5.24e-2, 1.35e-2, 3.42e-3, 8.61e-4 (1.96, 1.98, 1.99). Same
 * assertions as above. */
static void test_thinnest_slip_zone_initial_slip(void **state) {
  (void)state;
  const double meas[2][NMESH] = {{2.56e-2, 6.45e-3, 1.62e-3, 4.04e-4},
                                 {5.24e-2, 1.35e-2, 3.42e-3, 8.61e-4}};
  const char *const what[2] = {"thinnest slip zone, Hertz s(x,0)",
                               "thinnest slip zone, punch s(x,0)"};
  thin_initial_slip(1e-4, what, meas);
}

/* ------------------------------------------------------------ shear */

/* int_0^a q dx by the trapezoid rule on the case's nodes. */
static double shear_half(fw_case *c) {
  size_t n = 0;
  assert_int_equal(fw_get_nodes(c, CAP, xb, &n), FW_OK);
  assert_true(n <= CAP);
  assert_int_equal(fw_get_shear(c, n, xb, vb), FW_OK);
  double s = 0;
  for (size_t j = 0; j + 1 < n; j++) s += 0.5 * (vb[j] + vb[j + 1]) * (xb[j + 1] - xb[j]);
  return s;
}

/* The shear at Q = Q* carries Q*: int_0^a q-bar dx = (P-bar - Q-bar)/2.
 * At N = 0 the discrete q = p - q* misses it by the interpolation error of
 * q* = pi-bar(., c*) on the mesh (the p part carries exactly P-bar/2).
 * Measured relative errors at n = 50, 100, 200, 400: d = 0.002: 4.97e-4,
 * 9.56e-5, 1.13e-5, 2.24e-6; Hertz: 1.23e-3, 2.90e-4, 7.06e-5, 1.74e-5
 * (Q_bar = 0.31e-5); d = 0.002, Q_bar = 0.788e-6, n = 100: 2.60e-4.
 * Asserted: below 1.5 x measured.
 * Later (2000 cycles and BDF2 blocks to N = 1e5, n = 100, Q_bar = 0.788e-6)
 * only p has changed and it still carries P-bar/2, so the integral equals
 * its N = 0 value to the load tolerance (1e-11 of P-bar/2, see
 * test_contact.c), a sharper check than the discretisation error. */
static void test_shear_integrates_to_q_star(void **state) {
  (void)state;
  const double meas_punch[NMESH] = {4.97e-4, 9.56e-5, 1.13e-5, 2.24e-6};
  const double meas_hertz[NMESH] = {1.23e-3, 2.90e-4, 7.06e-5, 1.74e-5};
  const double want_hi = 0.5 * (FWT_P_BAR - FWT_Q_BAR_HI);
  for (int k = 0; k < NMESH; k++) {
    fw_case *c = make(FWT_Q_BAR_HI, FWT_D_BAR, MESHES[k], FW_SCHEME_TRAPEZOID);
    assert_close(shear_half(c), want_hi, 1.5 * meas_punch[k], 0);
    fw_case_destroy(c);
    c = make(FWT_Q_BAR_HI, 0.0, MESHES[k], FW_SCHEME_TRAPEZOID);
    assert_close(shear_half(c), want_hi, 1.5 * meas_hertz[k], 0);
    fw_case_destroy(c);
  }
  const double want_lo = 0.5 * (FWT_P_BAR - FWT_Q_BAR_LO);
  fw_case *c = make(FWT_Q_BAR_LO, FWT_D_BAR, 100, FW_SCHEME_BDF2);
  double I0 = shear_half(c);
  assert_close(I0, want_lo, 1.5 * 2.60e-4, 0);
  for (int k = 0; k < 2000; k++) assert_int_equal(fw_step_cycle(c), FW_OK);
  assert_close(shear_half(c), I0, 0, 1e-11 * 0.5 * FWT_P_BAR);
  assert_int_equal(fwt_run_blocks(c, 1e5, 0.02, 8, NULL, NULL, NULL), FW_OK);
  assert_close(shear_half(c), I0, 0, 1e-11 * 0.5 * FWT_P_BAR);
  fw_case_destroy(c);
}

/* fw_slip_sigma's K q = K p - K q* (K q* of the case at the fixed rows, a
 * sum at the row of b) against the plain sum of K (p - q*) - kc . (p - q*)
 * on the last solve's matrix, after N = 0 and after some blocks (the edge
 * has moved, nodes have joined). Both round to within 4 eps of the sums of
 * the terms' magnitudes. */
static void test_sigma_against_plain_product(void **state) {
  (void)state;
  fw_case *c = fwt_paper_case(FWT_Q_BAR_HI, 0.5, 100, FW_SCHEME_BDF2);
  assert_non_null(c);
  for (int run = 0; run < 2; run++) {
    if (run) assert_int_equal(fw_advance(c, 3e4), FW_OK);
    const fw_disc *d = &c->disc;
    const fw_work *wk = &d->wk;
    int m = c->integ.cur->m, n = m + 1, ic = d->mesh.ic;
    assert_true(ic + 1 < m);
    static double kp[CAP], q[CAP], sig[CAP];
    for (int i = 0; i < n; i++) {
      kp[i] = 0;
      for (int j = 0; j < n; j++) kp[i] += wk->K[i + (size_t)j * n] * wk->pc[j];
    }
    fw_slip_sigma(d, n, wk->K, wk->kc, kp, wk->pc, q, sig);
    double kq = 0, kq_mag = 0;
    for (int j = 0; j < n; j++) {
      double qj = wk->pc[j] - d->qstar[j];
      assert_true(q[j] == qj);
      kq += wk->kc[j] * qj;
      kq_mag += fabs(wk->kc[j]) * (fabs(wk->pc[j]) + fabs(d->qstar[j]));
    }
    for (int i = 0; i <= ic; i++) assert_true(sig[i] == 0.0);
    for (int i = ic + 1; i < n; i++) {
      double want = -kq, mag = kq_mag;
      for (int j = 0; j < n; j++) {
        double Kij = wk->K[i + (size_t)j * n];
        want += Kij * (wk->pc[j] - d->qstar[j]);
        mag += fabs(Kij) * (fabs(wk->pc[j]) + fabs(d->qstar[j]));
      }
      assert_close(sig[i], want, 0, 4 * FW_EPS * mag);
    }
  }
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_slip_zero_inside_stick_zone),
      cmocka_unit_test(test_slip_zero_at_c_star),
      cmocka_unit_test(test_wear_zero_in_stick_zone),
      cmocka_unit_test(test_slip_references_agree),
      cmocka_unit_test(test_hertz_initial_slip),
      cmocka_unit_test(test_punch_initial_slip),
      cmocka_unit_test(test_thin_slip_zone_initial_slip),
      cmocka_unit_test(test_thinnest_slip_zone_initial_slip),
      cmocka_unit_test(test_shear_integrates_to_q_star),
      cmocka_unit_test(test_sigma_against_plain_product),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
