/* Unit tests of profile.c: the flat punch with rounded edges (7.1), the
 * half-width equation, the contact pressure pi-bar(x, a) (C1) and the outer
 * Hilbert transform F with its antiderivatives H, M.
 *
 * Everything is checked against something computed independently here: the
 * printed profile (7.1), GSL quadrature of the load and of the contact
 * equation (a Cauchy principal value), the Hertz closed forms (d = 0),
 * a cancellation-free quadrature form of the half-width equation (3.7), and
 * centred differences. Dimensionless, R = 1. Two size regimes: the paper's
 * (d = 0.002, P-bar = 0.631e-5, a ~ 5e-3) and O(1).
 *
 * Quadrature tolerances: GSL is asked for epsrel QREL = 1e-12 and the test
 * tolerance is 2 x the reported abserr plus a rounding allowance; the factor 2
 * covers GSL's abserr being an estimate, not a bound. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"

/* ------------------------------------------------------------ helpers */

/* The closed form of the outer Hilbert transform F (derived in profile.c's
 * comment), written out here: the tests check it against quadrature and that
 * fw_punch_outer_H' = F and fw_punch_outer_M' = x F. */
static double outer_F(double x, double a, double d) {
  double k = sqrt((x - a) * (x + a)), b = sqrt((a - d) * (a + d));
  double psi = atan2(k * d, x * b), beta = atan2(b, k);
  return (2.0 / M_PI) * (-acos(d / a) * k + x * (0.5 * M_PI - psi) - d * beta);
}

/* (7.1) as printed, R = 1, written out here independently of profile.c. */
static double f71(double x, double d) {
  if (x < -d) return 0.5 * (x + d) * (x + d);
  if (x < d) return 0.0;
  return 0.5 * (x - d) * (x - d);
}
static double df71(double x, double d) {
  if (x < -d) return x + d;
  if (x < d) return 0.0;
  return x - d;
}

typedef struct { double a, d; } punch;

static double p_of(double t, void *par) {
  const punch *s = par;
  return fw_punch_pressure(t, s->a, s->d);
}
static double t2p_of(double t, void *par) { return t * t * p_of(t, par); }

/* Breakpoints of the pressure on [-a, a]: its derivative is log-singular at
 * x = -d, d (kinks of f'), and it has square-root ends. */
static int pressure_breaks(double a, double d, double *br) {
  int n = 0;
  br[n++] = -a;
  if (d > 0) { br[n++] = -d; br[n++] = d; }
  br[n++] = a;
  return n;
}

/* Cancellation-free quadrature form of the half-width equation from (3.7):
 * lhs(a) = -int sqrt((a-t)/(a+t)) f'(t) dt = 2 int_d^a t (t - d)/sqrt(a^2-t^2)
 * dt; with t = a sin(th_d + phi), th_d = asin(d/a), the integrand becomes
 * 2 a sin(th) * 2a cos(th_d + phi/2) sin(phi/2) dphi over
 * [0, acos(d/a)], smooth and positive (no cancellation, no singularity).
 * The angles are taken by atan2 of sqrt((a-d)(a+d)) with a - d exact, so
 * they stay accurate when a -> d. */
typedef struct { double a, thd; } lhsq;
static double lhs_integrand(double phi, void *par) {
  const lhsq *s = par;
  return 4.0 * s->a * s->a * sin(s->thd + phi) * cos(s->thd + 0.5 * phi) *
         sin(0.5 * phi);
}
static double lhs_by_quadrature(double a, double d, double *err) {
  double b = sqrt((a - d) * (a + d));
  lhsq s = {a, atan2(d, b)};
  double pts[2] = {0.0, atan2(b, d)};
  return quad(lhs_integrand, &s, pts, 2, err);
}

static void paper_a0(double *a0, double *d) {
  char msg[FW_MSG_LEN];
  *d = 0.002;
  assert_int_equal(fw_halfwidth_solve(0.631e-5, *d, a0, msg), FW_OK);
}

/* ------------------------------------------------------------ f, f' */

static void test_profile_matches_71(void **state) {
  (void)state;
  const double ds[2] = {0.002, 0.7};
  for (int k = 0; k < 2; k++) {
    double d = ds[k];
    const double xs[] = {-3 * d, -d - 1e-3 * d, -d, -0.5 * d, 0, 0.25 * d,
                         d,      d + 1e-9 * d, 1.5 * d, 4 * d};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      /* (|x| - d)^2/2 vs (x -+ d)^2/2: one subtraction differs in rounding
       * (|x| - d exact vs x + d exact for x < 0 by sign symmetry), so 2 eps */
      assert_close(fw_profile_f(xs[i], d), f71(xs[i], d), 2 * FW_EPS, 0);
    }
    /* even f (exact: |x| is exact) */
    assert_true(fw_profile_f(-1.3 * d, d) == fw_profile_f(1.3 * d, d));
  }
}

/* ------------------------------------------------------------ pressure */

/* Hertz limit d = 0 (Johnson, Contact Mechanics 4.2): sqrt(a^2 - x^2)/pi.
 * The code forms 2 sqrt((a-x)(a+x)) acos(0)/pi^2: about 6 roundings of
 * <= eps/2 each, so 4 eps relative. */
static void test_pressure_hertz_limit(void **state) {
  (void)state;
  const double as[2] = {3.55e-3, 1.0};
  for (int k = 0; k < 2; k++) {
    double a = as[k];
    for (int i = -10; i <= 10; i++) {
      double x = a * i / 10.5;
      assert_close(fw_punch_pressure(x, a, 0.0), sqrt(a * a - x * x) / M_PI,
                   4 * FW_EPS, 0);
    }
  }
}

/* Even in x and zero at and beyond |x| = a; near the edge a square root
 * p(a - h) ~ K sqrt(h) with K from the Plemelj solution (3.6) independently:
 *   K = sqrt(2a)/pi^2 int_{-a}^{a} (f'(t) - f'(a)) / ((t - a) sqrt(a^2-t^2)) dt
 * (the divided difference is bounded, in 0..1; t = a sin th removes the
 * 1/sqrt). */
typedef struct { double a, d; } edgeK;
static double edge_integrand(double th, void *par) {
  const edgeK *s = par;
  double t = s->a * sin(th);
  if (t == s->a) return 1.0; /* divided difference at t = a: f''(a) = 1 */
  return (df71(t, s->d) - df71(s->a, s->d)) / (t - s->a);
}

static void test_pressure_even_and_edge(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  const punch cases[3] = {{a0, d}, {1.0, 0.4}, {1.0, 0.0}};
  for (int k = 0; k < 3; k++) {
    double a = cases[k].a, dd = cases[k].d;
    double pmax = fw_punch_pressure(0, a, dd);
    /* evenness: p(-x) sums the same three terms in another order (y is odd
     * exactly: asin and tan are odd in IEEE arithmetic), the terms are each
     * at most ~2a in size, so the difference is a few eps * a / pi^2; pmax is
     * ~a/pi^2 ... 2a/pi^2 here, hence 8 eps pmax. */
    for (int i = 1; i < 20; i++) {
      double x = a * i / 20.0;
      assert_close(fw_punch_pressure(-x, a, dd), fw_punch_pressure(x, a, dd),
                   0, 8 * FW_EPS * pmax);
    }
    assert_true(fw_punch_pressure(a, a, dd) == 0.0);
    assert_true(fw_punch_pressure(-a, a, dd) == 0.0);
    assert_true(fw_punch_pressure(1.5 * a, a, dd) == 0.0);
    /* edge coefficient */
    edgeK e = {a, dd};
    double pts[4] = {-M_PI / 2, -asin(dd / a), asin(dd / a), M_PI / 2};
    double err;
    double I = dd > 0 ? quad(edge_integrand, &e, pts, 4, &err)
                      : quad(edge_integrand, &e, (double[]){-M_PI / 2, M_PI / 2},
                             2, &err);
    double K = sqrt(2 * a) / (M_PI * M_PI) * I;
    if (dd == 0.0) assert_close(K, sqrt(2 * a) / M_PI, 2 * QREL, 0);
    /* p(a - h) = K sqrt(h) (1 + O(h/(a - d))): p is sqrt(a - x) times a
     * function analytic in x near a with scale a - d, so at h = 1e-7 (a - d)
     * the relative deviation is 1e-7 times an O(1) coefficient; allowed 1e-5
     * (coefficient <= 100) plus 2 abserr of the quadrature of K. Rounding:
     * asin(x/a) near 1 carries eps/sqrt(2h/a) ~ 1e-12, far below. */
    double h = 1e-7 * (a - dd);
    assert_close(fw_punch_pressure(a - h, a, dd), K * sqrt(h), 1e-5 + 2 * err / I, 0);
    assert_close(fw_punch_pressure(-a + h, a, dd), K * sqrt(h), 1e-5 + 2 * err / I, 0);
  }
}

/* Load condition: int_{-a}^{a} pi-bar(x, a) dx = lhs(a)/pi (section 7 with
 * C4), by GSL qagp with breakpoints -a, -d, d, a. Rounding in lhs: the two
 * terms a^2 acos(d/a), d sqrt(a^2-d^2) have a ratio to their difference of at
 * most 2 for these a/d, so 8 eps relative; quadrature 2 abserr. */
static void test_pressure_integrates_to_load(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  const punch cases[5] = {{a0, d}, {3.55e-3, 0.0}, {1.0, 0.3}, {1.0, 0.0},
                          {2.0, 1.2}};
  for (int k = 0; k < 5; k++) {
    punch s = cases[k];
    double br[4], err;
    int n = pressure_breaks(s.a, s.d, br);
    double load = quad(p_of, &s, br, n, &err);
    assert_close(load, fw_halfwidth_lhs(s.a, s.d) / M_PI, 8 * FW_EPS,
                 2 * err);
    /* the same left side from the cancellation-free form (3.7) */
    double e2, l2 = lhs_by_quadrature(s.a, s.d, &e2);
    assert_close(fw_halfwidth_lhs(s.a, s.d), l2, 8 * FW_EPS, 2 * e2);
  }
}

/* The contact equation (4.8) with w = 0 differentiated in x, dimensionless:
 * PV int_{-a}^{a} p(t)/(x - t) dt = f'(x), |x| < a. GSL gives
 * int p(t)/(t - x) dt, hence the minus sign. Points: 0, inside the flat
 * part, at the kink x = d (symmetric form), on the rounded part, close to the
 * edge and negative x. Tolerance: 2 abserr plus the rounding of p (a few eps
 * of pmax per value) times int |1/(t - x)| over the interval outside the
 * window, <= 2 ln(2a/r) + 2 <= 40 here: 64 eps pmax * 40. */
static void test_pressure_solves_contact_equation(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  const punch cases[4] = {{a0, d}, {1.0, 0.3}, {1.0, 0.0}, {1.0, 0.9}};
  for (int k = 0; k < 4; k++) {
    punch s = cases[k];
    double a = s.a, dd = s.d, pmax = fw_punch_pressure(0, a, dd);
    double br[4];
    int n = pressure_breaks(a, dd, br);
    qabs_scale = pmax;
    const double xs[] = {0.0,           0.5 * dd,       dd,
                         -dd,           0.5 * (a + dd), -0.5 * (a + dd),
                         0.97 * a,      a - 1e-3 * (a - dd),
                         -0.8 * a};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i], err;
      double H = -pv(p_of, &s, br, n, x, &err);
      assert_close(H, df71(x, dd), 0, 2 * err + 64 * FW_EPS * pmax * 40);
    }
  }
  qabs_scale = 0.0;
}

/* The printed pressure (denominators y1 + 1 and y1 - 1) against the
 * corrected one (C1): the printed variant also vanishes at x = a, but misses
 * the load: for the paper's a(0), d by 8.46 % and it
 * is not even in x. This documents why C1 is needed; the corrected form meets
 * the load to quadrature accuracy (test above). */
static double printed_raw(double x, double a, double d) {
  double y = tan(0.5 * asin(x / a)), y1 = tan(0.5 * asin(d / a));
  double r = 2 * sqrt(a * a - x * x) * acos(d / a);
  r += (x + d) * log(fabs((y1 + y) / (y1 + 1)));
  r -= (x - d) * log(fabs((y1 - y) / (y1 - 1)));
  return r / (M_PI * M_PI);
}
static double printed_pressure(double x, void *par) {
  const punch *s = par;
  return fabs(x) >= s->a ? 0.0 : printed_raw(x, s->a, s->d);
}

static void test_pressure_printed_variant_misses_load(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  punch s = {a0, d};
  double br[4], err;
  int n = pressure_breaks(a0, d, br);
  double printed = quad(printed_pressure, &s, br, n, &err);
  double corrected = quad(p_of, &s, br, n, &err);
  double P = 0.631e-5;
  assert_close(corrected, P, 1e-11, 2 * err);
  double miss = printed / P - 1;
  assert_true(miss > 0.08 && miss < 0.09);
  assert_true(fabs(printed_pressure(0.5 * a0, &s) -
                   printed_pressure(-0.5 * a0, &s)) >
              0.1 * printed_pressure(0.5 * a0, &s));
  /* it does vanish at x = a (y = y(a) = 1 up to rounding: both logs are
   * ln(1 + O(eps)), times <= 2a, so 8 eps a / pi^2) */
  assert_close(printed_raw(a0, a0, d), 0.0, 0, 8 * FW_EPS * a0 / (M_PI * M_PI));
}

/* ------------------------------------------------------------ half-width */

/* Round trip fw_halfwidth_solve -> lhs(a) = pi load, checked with the
 * independent quadrature form; Hertz d = 0: a^2 = 2 load exactly.
 * Tolerance: the root is bracketed to 4 eps relative in a; lhs' a/lhs = 2
 * a^2 acos(d/a)/lhs <= kappa (computed below), so kappa * 4 eps, plus the
 * rounding of lhs itself (8 eps: see above) and 2 abserr. */
static void test_halfwidth_solve_round_trip(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  /* (load, d) of the paper's sizes and O(1); the regime a -> d is the
   * next test */
  const double cases[][2] = {{0.631e-5, 0.002}, {0.31e-5, 0.002},
                             {0.788e-6, 0.002}, {0.631e-5, 0.0},
                             {0.788e-6, 0.0},   {0.5, 0.3},
                             {10.0, 0.3},       {0.5, 0.0},
                             {10.0, 0.0},       {0.2, 0.5}};
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
      double a = NAN, load = cases[i][0], d = cases[i][1];
      assert_int_equal(fw_halfwidth_solve(load, d, &a, msg), FW_OK);
      assert_true(a > d);
      double err, l = lhs_by_quadrature(a, d, &err);
      double kappa = 2 * a * a * acos(d / a) / l;
      /* rounding of the library's closed form: each term's size times its
       * condition (acos at z = d/a: z/(sqrt(1-z^2) acos z); a^2 - d^2:
       * a^2/(a^2-d^2)), over the difference l */
      double b = sqrt(a * a - d * d);
      double cond = (a * a * acos(d / a) + a * d / sqrt(1 - (d / a) * (d / a)) +
                     d * b + d * a * a / b) / l;
      assert_close(l, M_PI * load, (4 * kappa + 4 * cond) * FW_EPS, 2 * err);
      if (d == 0.0) /* Hertz: a = sqrt(2 load); 4 eps bracket + 2 eps */
        assert_close(a, sqrt(2 * load), 6 * FW_EPS, 0);
    }
}

/* Q* -> mu P: the load of the c* equation, Q-bar, tends to 0 and the root to
 * d + tiny, where the left side behaves like (4/3) sqrt(2d) (a - d)^(3/2).
 * Check the bracketing solver: a > d, and the exact half-width equation
 * (cancellation-free quadrature form) holds to 1e-10 relative, down to
 * Q-bar/P-bar = 1.6e-5 at the paper's d (Q* / (mu P) = 0.99998,
 * (a - d)/d = 1.2e-3). See the report: closer to d the library's closed form
 * a^2 acos(d/a) - d sqrt(a^2 - d^2) loses ~0.1 (d/(a-d))^2 eps relative to
 * cancellation (1.5e-7 at (a - d)/d = 1e-5), so this check is not extended
 * further. */
static void test_halfwidth_tiny_load(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  const double d = 0.002;
  const double loads[] = {1e-8, 1e-9, 1e-10};
  for (size_t i = 0; i < sizeof loads / sizeof *loads; i++) {
    double a = NAN;
    assert_int_equal(fw_halfwidth_solve(loads[i], d, &a, msg), FW_OK);
    assert_true(a > d);
    double e = a - d;
    /* leading-order root of the (a - d)^(3/2) law, independent sanity */
    double e0 = pow(M_PI * loads[i] / (4.0 / 3.0 * sqrt(2 * d)), 2.0 / 3.0);
    assert_close(e, e0, 2 * e0 / d, 0); /* next order is O(e/d) */
    double err, l = lhs_by_quadrature(a, d, &err);
    assert_close(l, M_PI * loads[i], 1e-10, 2 * err);
  }
  /* and the O(1) version of the same regime (d = 1) */
  double a = NAN;
  assert_int_equal(fw_halfwidth_solve(2.5e-5 * 1.0, 1.0, &a, msg), FW_OK);
  double err, l = lhs_by_quadrature(a, 1.0, &err);
  assert_true(a > 1.0);
  assert_close(l, M_PI * 2.5e-5, 1e-10, 2 * err);
}

/* ------------------------------------------------------------ outer F, H, M */

/* F(x) = int_{-a}^{a} p(t)/(x - t) dt for x > a (regular integral), by
 * qagp. Rounding of F: terms of size ~x, result ~ load/x for x >> a; the
 * x tested are <= 20 a, so 64 eps x covers it. */
static void test_outer_F_by_quadrature(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  const punch cases[4] = {{a0, d}, {1.0, 0.3}, {1.0, 0.0}, {1.0, 0.95}};
  for (int k = 0; k < 4; k++) {
    punch s = cases[k];
    double a = s.a, dd = s.d;
    double br[4];
    int n = pressure_breaks(a, dd, br);
    const double xs[] = {a * (1 + 1e-3), 1.05 * a, 1.5 * a, 3 * a, 20 * a};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i], err;
      double F = -pv(p_of, &s, br, n, x, &err);
      assert_close(outer_F(x, a, dd), F, 0, 2 * err + 64 * FW_EPS * x);
      /* negative x: F is odd (the integral of an even p) */
      double Fm = -pv(p_of, &s, br, n, -x, &err);
      assert_close(-outer_F(x, a, dd), Fm, 0, 2 * err + 64 * FW_EPS * x);
    }
    /* Hertz closed form (Johnson 2.4): x - sqrt(x^2 - a^2) for p = sqrt/pi */
    if (dd == 0.0)
      for (double x = a; x < 10 * a; x *= 1.37)
        assert_close(outer_F(x, a, 0.0), x - sqrt(x * x - a * a), 0,
                     8 * FW_EPS * x);
  }
}

/* F(a) = f'(a) (the Hilbert transform of a square-root-edge density is
 * continuous across the edge) and F(x) ~ load/x at infinity. With the
 * moments of the even p, x F(x) = load + m2/x^2 + m4/x^4 + ..., and
 * m4 <= a^2 m2, so |x F - load - m2/x^2| <= m2 (a/x)^2/x^2/(1 - (a/x)^2).
 * load and m2 by quadrature. Rounding: F has terms of size x cancelling to
 * load/x, error ~16 eps x, so x F carries 16 eps x^2. */
static void test_outer_F_limits(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  const punch cases[3] = {{a0, d}, {1.0, 0.3}, {1.0, 0.0}};
  for (int k = 0; k < 3; k++) {
    punch s = cases[k];
    double a = s.a, dd = s.d;
    /* 4 eps: a - d in both, (2/pi)(pi/2) roundings */
    assert_close(outer_F(a, a, dd), df71(a, dd), 4 * FW_EPS, 0);
    double br[4], e1, e2;
    int n = pressure_breaks(a, dd, br);
    double load = quad(p_of, &s, br, n, &e1);
    double m2 = quad(t2p_of, &s, br, n, &e2);
    const double xs[] = {30 * a, 100 * a};
    for (int i = 0; i < 2; i++) {
      double x = xs[i], r = a / x;
      double bound = m2 * r * r / (x * x) / (1 - r * r);
      assert_close(x * outer_F(x, a, dd), load + m2 / (x * x), 0,
                   bound + 2 * e1 + 2 * e2 / (x * x) + 16 * FW_EPS * x * x);
    }
  }
}

/* H' = F and M' = x F by centred differences: error h^2 |F''|/6 (resp.
 * h^2 |(xF)''|/6) plus rounding 2 * 16 eps max|H|/(2h) (H, M are sums of a
 * few terms of their own size, each rounded to ~4 eps, two values). F'' is
 * bounded by a second difference of F with a larger step (times 2 for
 * safety), x >= 1.2 a keeps F'' moderate. h = 1e-4 x balances both. */
static void test_outer_H_M_derivatives(void **state) {
  (void)state;
  double a0, d;
  paper_a0(&a0, &d);
  const punch cases[4] = {{a0, d}, {1.0, 0.3}, {1.0, 0.0}, {3.55e-3, 0.0}};
  for (int k = 0; k < 4; k++) {
    double a = cases[k].a, dd = cases[k].d;
    const double xs[] = {1.2 * a, 1.7 * a, 3 * a, 8 * a};
    for (int i = 0; i < 4; i++) {
      double x = xs[i], h = 1e-4 * x, h2 = 1e-2 * x;
      double F = outer_F(x, a, dd);
      double F2 = fabs(outer_F(x + h2, a, dd) - 2 * F +
                       outer_F(x - h2, a, dd)) /
                  (h2 * h2);
      /* (xF)'' = 2F' + x F''; |F'| <= |F(x+h2) - F(x-h2)|/(2 h2) + h2^2 F'''
       * ... bounded in the same way with a factor 2 */
      double F1 = fabs(outer_F(x + h2, a, dd) -
                       outer_F(x - h2, a, dd)) /
                  (2 * h2);
      double Hp = fw_punch_outer_H(x + h, a, dd), Hm = fw_punch_outer_H(x - h, a, dd);
      double dH = (Hp - Hm) / (2 * h);
      double tolH = 2 * h * h * F2 / 6 +
                    32 * FW_EPS * fmax(fabs(Hp), fabs(Hm)) / (2 * h);
      assert_close(dH, F, 0, tolH);
      double Mp = fw_punch_outer_M(x + h, a, dd), Mm = fw_punch_outer_M(x - h, a, dd);
      double dM = (Mp - Mm) / (2 * h);
      double tolM = 2 * h * h * (2 * F1 + x * F2) / 6 +
                    32 * FW_EPS * fmax(fabs(Mp), fabs(Mm)) / (2 * h);
      assert_close(dM, x * F, 0, tolM);
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_profile_matches_71),
      cmocka_unit_test(test_pressure_hertz_limit),
      cmocka_unit_test(test_pressure_even_and_edge),
      cmocka_unit_test(test_pressure_integrates_to_load),
      cmocka_unit_test(test_pressure_solves_contact_equation),
      cmocka_unit_test(test_pressure_printed_variant_misses_load),
      cmocka_unit_test(test_halfwidth_solve_round_trip),
      cmocka_unit_test(test_halfwidth_tiny_load),
      cmocka_unit_test(test_outer_F_by_quadrature),
      cmocka_unit_test(test_outer_F_limits),
      cmocka_unit_test(test_outer_H_M_derivatives),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
