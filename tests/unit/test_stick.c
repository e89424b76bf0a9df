/* Unit tests of stick.c: the stick zone c* (7.2) and q*(x) = pi-bar(x, c*)
 * (3.6), dimensionless (C3, C4): q-bar = 2q/(pi mu E*), so (3.4)-(3.5) read
 *   PV int_{-c*}^{c*} q*(t)/(x - t) dt = f'(x), |x| < c*,
 *   int_{-c*}^{c*} q* dt = Q-bar, q*(+-c*) = 0,
 * and (3.7) reads -int_{-c}^{c} sqrt((c-t)/(c+t)) f'(t) dt = pi Q-bar.
 * Checked by GSL quadrature of these equations themselves and of the
 * Plemelj form (3.6), and the Mindlin-Cattaneo closed form for d = 0.
 *
 * Quadrature tolerances: epsrel QREL = 1e-12, test tolerance 2 x the reported
 * abserr (an estimate, not a bound) plus a stated rounding allowance. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"

/* ------------------------------------------------------------ helpers */

/* (7.1) as printed, R = 1, written out here independently of profile.c. */
static double df71(double x, double d) {
  if (x < -d) return x + d;
  if (x < d) return 0.0;
  return x - d;
}


static const double PBAR = 0.631e-5, DBAR = 0.002;
static const double QBARS[2] = {0.31e-5, 0.788e-6};

typedef struct { double c, d; } stick;

static double qstar_of(double t, void *par) {
  const stick *s = par;
  return fw_stick_qstar(t, s->c, s->d);
}

static int qstar_breaks(const stick *s, double *br) {
  int n = 0;
  br[n++] = -s->c;
  if (s->d > 0) { br[n++] = -s->d; br[n++] = s->d; }
  br[n++] = s->c;
  return n;
}

/* The cases: the paper's two (Q-bar, d) and O(1) ones, with d = 0 too. */
typedef struct { double Q, d; } qcase;
static const qcase CASES[] = {{0.31e-5, 0.002}, {0.788e-6, 0.002},
                              {0.31e-5, 0.0},   {0.5, 0.3},
                              {0.05, 0.3},      {0.5, 0.0}};
#define NCASES (sizeof CASES / sizeof *CASES)

/* Relative accuracy of the load carried by the computed c*: the root is
 * bracketed to 4 eps relative and the load's logarithmic derivative in c is
 * kappa = 2 c^2 acos(d/c)/lhs; the library's closed form of lhs rounds
 * with relative error cond eps, cond = (each term's size times its
 * condition: acos at z = d/c: z/(sqrt(1-z^2) acos z); c^2 - d^2:
 * c^2/(c^2-d^2)) / lhs. Hence (4 kappa + 4 cond) eps. */
static double load_rtol(double c, double d) {
  double lhs = fw_halfwidth_lhs(c, d), b = sqrt((c - d) * (c + d));
  double kappa = 2 * c * c * acos(d / c) / lhs;
  double cond = (c * c * acos(d / c) + c * d / sqrt(1 - (d / c) * (d / c)) +
                 d * b + d * c * c / b) / lhs;
  return (4 * kappa + 4 * cond) * FW_EPS;
}

static stick solve_case(qcase q) {
  char msg[FW_MSG_LEN];
  stick s = {NAN, q.d};
  assert_int_equal(fw_stick_solve(q.Q, q.d, &s.c, msg), FW_OK);
  return s;
}

/* (3.7) itself by quadrature: with t = c sin th, sqrt((c-t)/(c+t)) dt =
 * c (1 - sin th) dth, so pi Q-bar = -int_{-pi/2}^{pi/2} c (1 - sin th)
 * f'(c sin th) dth (smooth between the kinks th = +-asin(d/c)). Tolerance
 * load_rtol (above) + 2 abserr. */
static double s37_integrand(double th, void *par) {
  const stick *s = par;
  return -s->c * (1 - sin(th)) * df71(s->c * sin(th), s->d);
}

static void test_cstar_satisfies_37(void **state) {
  (void)state;
  for (size_t i = 0; i < NCASES; i++) {
    stick s = solve_case(CASES[i]);
    double c = s.c, d = s.d;
    assert_true(c > d);
    double th = asin(d / c), err;
    double pts[4] = {-M_PI / 2, -th, th, M_PI / 2};
    double lhs = d > 0 ? quad(s37_integrand, &s, pts, 4, &err)
                       : quad(s37_integrand, &s, (double[]){-M_PI / 2, M_PI / 2},
                              2, &err);
    assert_close(lhs, M_PI * CASES[i].Q, load_rtol(c, d), 2 * err);
  }
}

/* (3.5): q*(+-c*) = 0, int_0^{c*} q* = Q-bar/2, and q* > 0 inside (section 5:
 * q*_inf = q* > 0 in |x| < c*). */
static void test_qstar_load_and_ends(void **state) {
  (void)state;
  for (size_t i = 0; i < NCASES; i++) {
    stick s = solve_case(CASES[i]);
    assert_true(fw_stick_qstar(s.c, s.c, s.d) == 0.0);
    assert_true(fw_stick_qstar(-s.c, s.c, s.d) == 0.0);
    for (int k = 0; k < 50; k++) {
      double x = s.c * (k + 0.5) / 50;
      assert_true(fw_stick_qstar(x, s.c, s.d) > 0);
      assert_true(fw_stick_qstar(-x, s.c, s.d) > 0);
    }
    double pts[3] = {0, s.d, s.c}, err;
    double half = s.d > 0 ? quad(qstar_of, &s, pts, 3, &err)
                          : quad(qstar_of, &s, (double[]){0, s.c}, 2, &err);
    /* c* carries its error into the load (load_rtol), plus 2 abserr */
    assert_close(half, CASES[i].Q / 2, load_rtol(s.c, s.d), 2 * err);
  }
}

/* (3.4): PV int q*(t)/(x - t) dt = f'(x) in |x| < c* (GSL: int q/(t - x),
 * so the minus sign). Points in the flat part, at the kinks x = +-d, on the
 * rounded part, near the stick-zone edge and negative. Tolerance: 2 abserr
 * plus 64 eps qmax times the kernel's L1 norm outside the window
 * (<= 2 ln(2c/r) + 2 <= 40 here). */
static void test_qstar_solves_34(void **state) {
  (void)state;
  for (size_t i = 0; i < NCASES; i++) {
    stick s = solve_case(CASES[i]);
    double c = s.c, d = s.d, qmax = fw_stick_qstar(0, c, d);
    double br[4];
    int n = qstar_breaks(&s, br);
    qabs_scale = qmax;
    const double xs[] = {0.0,        0.6 * d,         d,        -d,
                         0.5 * (c + d), -0.5 * (c + d), 0.99 * c, -0.999 * c};
    for (size_t k = 0; k < sizeof xs / sizeof *xs; k++) {
      double err, x = xs[k];
      double H = -pv(qstar_of, &s, br, n, x, &err);
      assert_close(H, df71(x, d), 0, 2 * err + 64 * FW_EPS * qmax * 40);
    }
    qabs_scale = 0.0;
  }
}

/* q* pointwise against the Plemelj form (3.6), regularised: since
 * PV int_{-c}^{c} dt/((t - x) sqrt(c^2 - t^2)) = 0 for |x| < c,
 *   q*(x) = sqrt(c^2-x^2)/pi^2 int_{-pi/2}^{pi/2} (f'(c sin th) - f'(x)) /
 *           (c sin th - x) dth,
 * a bounded divided difference (values in [0, 1]); breakpoints at the kinks
 * +-asin(d/c) and at th_x (never evaluated by Gauss-Kronrod). Tolerance:
 * 2 abserr scaled, plus 16 eps qmax for the rounding of the closed form
 * (three terms of size <= 2c summed, logs). */
typedef struct { double c, d, x; } plemelj;
static double plemelj_integrand(double th, void *par) {
  const plemelj *s = par;
  double t = s->c * sin(th);
  return (df71(t, s->d) - df71(s->x, s->d)) / (t - s->x);
}

static void test_qstar_matches_36(void **state) {
  (void)state;
  for (size_t i = 0; i < NCASES; i++) {
    stick s = solve_case(CASES[i]);
    double c = s.c, d = s.d, qmax = fw_stick_qstar(0, c, d);
    const double xs[] = {0.0, 0.3 * d, 0.5 * (c + d), -0.7 * c, 0.95 * c,
                         c * (1 - 1e-6)};
    for (size_t k = 0; k < sizeof xs / sizeof *xs; k++) {
      plemelj p = {c, d, xs[k]};
      double br[5], thx = asin(xs[k] / c);
      int n = 0;
      br[n++] = -M_PI / 2;
      double cand[3] = {-asin(d / c), thx, asin(d / c)};
      /* sorted unique breakpoints */
      for (int a = 0; a < 3; a++)
        for (int b = a + 1; b < 3; b++)
          if (cand[b] < cand[a]) { double t = cand[a]; cand[a] = cand[b]; cand[b] = t; }
      for (int a = 0; a < 3; a++)
        if (cand[a] > br[n - 1] && cand[a] < M_PI / 2) br[n++] = cand[a];
      br[n++] = M_PI / 2;
      double err, I = quad(plemelj_integrand, &p, br, n, &err);
      /* (c - x) exact: no cancellation at the edge */
      double w = sqrt((c - xs[k]) * (c + xs[k])) / (M_PI * M_PI);
      assert_close(fw_stick_qstar(xs[k], c, d), w * I, 0,
                   2 * w * err + 16 * FW_EPS * qmax);
    }
  }
}

/* Mindlin-Cattaneo (Johnson 7.2), d = 0: c* / a(0) = sqrt(1 - Q* / (mu P)) =
 * sqrt(Q-bar/P-bar), c*^2 = 2 Q-bar. Both half-widths bracketed to 4 eps
 * (plus ~2 eps of lhs rounding halved by the square root): 12 eps. */
static void test_mindlin_cattaneo(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  const double PQ[][2] = {{PBAR, 0.31e-5}, {PBAR, 0.788e-6}, {1.0, 0.25},
                          {1.0, 0.999}, {1.0, 1e-6}};
  for (size_t i = 0; i < sizeof PQ / sizeof *PQ; i++) {
    double a0, c;
    assert_int_equal(fw_halfwidth_solve(PQ[i][0], 0.0, &a0, msg), FW_OK);
    assert_int_equal(fw_stick_solve(PQ[i][1], 0.0, &c, msg), FW_OK);
    assert_close(c / a0, sqrt(PQ[i][1] / PQ[i][0]), 12 * FW_EPS, 0);
    assert_close(c * c, 2 * PQ[i][1], 12 * FW_EPS, 0);
    /* q* is the Hertz pressure of half-width c*: mu(sqrt(c^2-x^2))/pi */
    for (int k = -4; k <= 4; k++) {
      double x = c * k / 4.5;
      assert_close(fw_stick_qstar(x, c, 0.0), sqrt(c * c - x * x) / M_PI,
                   4 * FW_EPS, 0);
    }
  }
}

/* Section 7 (Ref. 6): c* > d always, and c* grows with Q-bar, staying below
 * a(0) for Q-bar < P-bar. Swept over Q-bar/P-bar from 1e-5 to 1 at the
 * paper's d and at d = 0.5 (O(1)). */
static void test_cstar_outside_flat_part(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  const double ds[2] = {DBAR, 0.5}, Ps[2] = {PBAR, 0.3};
  for (int j = 0; j < 2; j++) {
    double a0, prev = ds[j];
    assert_int_equal(fw_halfwidth_solve(Ps[j], ds[j], &a0, msg), FW_OK);
    for (double r = 1e-5; r < 1.0; r *= 3) {
      double c;
      assert_int_equal(fw_stick_solve(r * Ps[j], ds[j], &c, msg), FW_OK);
      assert_true(c > ds[j]);
      assert_true(c > prev);
      assert_true(c < a0);
      prev = c;
    }
  }
  for (int i = 0; i < 2; i++) {
    double c;
    assert_int_equal(fw_stick_solve(QBARS[i], DBAR, &c, msg), FW_OK);
    assert_true(c > DBAR);
  }
}

/* A non-positive load has no stick zone with c* > d: refused with a
 * message, not a confident number. */
static void test_stick_refuses_nonpositive_load(void **state) {
  (void)state;
  char msg[FW_MSG_LEN] = "";
  double c = NAN;
  assert_int_not_equal(fw_stick_solve(-1e-6, DBAR, &c, msg), FW_OK);
  assert_true(strlen(msg) > 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_cstar_satisfies_37),
      cmocka_unit_test(test_qstar_load_and_ends),
      cmocka_unit_test(test_qstar_solves_34),
      cmocka_unit_test(test_qstar_matches_36),
      cmocka_unit_test(test_mindlin_cattaneo),
      cmocka_unit_test(test_cstar_outside_flat_part),
      cmocka_unit_test(test_stick_refuses_nonpositive_load),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
