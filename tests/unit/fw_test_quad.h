/* The GSL quadrature helpers of the unit tests (test_profile, test_stick,
 * test_kernel, test_stress, test_asymptotic): an integrand type fn1 with its
 * GSL adapter, quad (qagp with breakpoints), pv (Cauchy principal value
 * int g(t)/(t - x) dt) and its window pv_window, and pwlin, an even
 * piecewise-linear function written independently of src/.
 *
 * Tolerance convention: GSL is asked for epsrel QREL = 1e-12 and absolute
 * target QREL * qabs_scale (qabs_scale, the size of the integrand, is set by
 * each test before integrating and reset to 0 after: an integral that is 0 by
 * symmetry cannot meet a relative target). The tests then allow 2 x the
 * reported abserr (an estimate, not a bound) plus a stated rounding
 * allowance. Every GSL status is asserted to be GSL_SUCCESS. */
#ifndef FW_TEST_QUAD_H
#define FW_TEST_QUAD_H
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>

#include "fw_test_util.h"

#define QREL 1e-12
#define QLIMIT 2000
/* Absolute target of the quadratures, QREL times the size of the integrand
 * (set by each test before integrating): an integral that is 0 by symmetry
 * cannot meet a relative target. One per test program. */
static double qabs_scale = 0.0;

typedef double (*fn1)(double t, void *par);

typedef struct {
  fn1 g;
  void *par;
  double x;  /* pole */
  int mode;  /* 0: g(t), 1: g(t)/(t - x), 2: (g(x+s) - g(x-s))/s */
} adapter;

static inline double gsl_adapter_value(double t, void *p) {
  const adapter *A = p;
  switch (A->mode) {
  case 1: return A->g(t, A->par) / (t - A->x);
  case 2: return (A->g(A->x + t, A->par) - A->g(A->x - t, A->par)) / t;
  default: return A->g(t, A->par);
  }
}

/* int over [pts[0], pts[n-1]] of g with breakpoints pts (GSL qagp). */
static inline double quad(fn1 g, void *par, const double *pts, int n,
                          double *err) {
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(QLIMIT);
  adapter A = {g, par, 0.0, 0};
  gsl_function F = {gsl_adapter_value, &A};
  double r = NAN;
  int st = gsl_integration_qagp(&F, (double *)pts, (size_t)n, QREL * qabs_scale, QREL,
                                QLIMIT, w, &r, err);
  gsl_integration_workspace_free(w);
  assert_int_equal(st, GSL_SUCCESS);
  return r;
}

/* The window of a principal value at x strictly inside the sorted
 * breakpoints br[0..n-1]: r = half the distance from x to the nearest
 * breakpoint other than x, and PV int_{x-r}^{x+r} g(t)/(t - x) dt, by GSL
 * qawc (weight 1/(t - x)) if x lies inside a smooth piece, or, if x is itself
 * a breakpoint (a kink of g), in the symmetric form
 * int_0^r (g(x+s) - g(x-s))/s ds (bounded integrand) by qags. Uses the
 * workspace w; returns the value, *r and *err (the abserr). */
static inline double pv_window(fn1 g, void *par, const double *br, int n,
                               double x, gsl_integration_workspace *w,
                               double *r, double *err) {
  int at_break = 0;
  double res = 0;
  *r = HUGE_VAL;
  for (int k = 0; k < n; k++) {
    if (br[k] == x) at_break = 1;
    else if (fabs(br[k] - x) < *r) *r = fabs(br[k] - x);
  }
  *r *= 0.5;
  adapter A = {g, par, x, at_break ? 2 : 0};
  gsl_function F = {gsl_adapter_value, &A};
  int st = at_break ? gsl_integration_qags(&F, 0.0, *r, QREL * qabs_scale,
                                           QREL, QLIMIT, w, &res, err)
                    : gsl_integration_qawc(&F, x - *r, x + *r, x,
                                           QREL * qabs_scale, QREL, QLIMIT, w,
                                           &res, err);
  assert_int_equal(st, GSL_SUCCESS);
  return res;
}

/* *res += int over [pts[0], pts[m-1]] of F (GSL qagp, breakpoints pts),
 * *err += its abserr. */
static inline void pv_add_qagp(gsl_function *F, double *pts, int m,
                               gsl_integration_workspace *w, double *res,
                               double *err) {
  double v, e;
  int st = gsl_integration_qagp(F, pts, (size_t)m, QREL * qabs_scale, QREL,
                                QLIMIT, w, &v, &e);
  assert_int_equal(st, GSL_SUCCESS);
  *res += v;
  *err += e;
}

/* Principal value int_lo^hi g(t)/(t - x) dt, g smooth between the sorted
 * breakpoints br[0..n-1] (br[0] = lo, br[n-1] = hi), x anywhere. Inside,
 * the window [x - r, x + r] goes to pv_window; the rest is an ordinary qagp
 * of g(t)/(t - x). *err sums the abserr. */
static inline double pv(fn1 g, void *par, const double *br, int n, double x,
                        double *err) {
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(QLIMIT);
  double lo = br[0], hi = br[n - 1], res = 0, e = 0, r = 0;
  *err = 0;
  adapter A = {g, par, x, 1};
  gsl_function F = {gsl_adapter_value, &A};
  if (x > lo && x < hi) {
    res = pv_window(g, par, br, n, x, w, &r, &e);
    *err += e;
    /* left and right remainders with the breakpoints outside the window */
    double pts[64];
    int m = 0;
    for (int k = 0; k < n && br[k] < x - r; k++) pts[m++] = br[k];
    pts[m++] = x - r;
    if (m >= 2) pv_add_qagp(&F, pts, m, w, &res, err);
    m = 0;
    pts[m++] = x + r;
    for (int k = 0; k < n; k++)
      if (br[k] > x + r) pts[m++] = br[k];
    if (m >= 2) pv_add_qagp(&F, pts, m, w, &res, err);
  } else {
    int st = gsl_integration_qagp(&F, (double *)br, (size_t)n, QREL * qabs_scale,
                                  QREL, QLIMIT, w, &res, &e);
    assert_int_equal(st, GSL_SUCCESS);
    *err = e;
  }
  gsl_integration_workspace_free(w);
  return res;
}

/* A piecewise-linear function on t[0..m], value v[k] at t[k] (k < m),
 * v[m] = 0, evaluated at |t| (even extension) and 0 beyond t[m]; written
 * here independently of kernel.c and stress.c. */
typedef struct {
  int m;
  const double *t, *v;
} pwlin;

static inline double pwlin_value(double t, void *par) {
  const pwlin *s = par;
  double u = fabs(t);
  if (u >= s->t[s->m]) return 0.0;
  int k = 0;
  while (s->t[k + 1] < u) k++;
  double vk1 = k + 1 < s->m ? s->v[k + 1] : 0.0;
  return s->v[k] + (vk1 - s->v[k]) * (u - s->t[k]) / (s->t[k + 1] - s->t[k]);
}
#endif
