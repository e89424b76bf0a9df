/* Unit tests of asymptotic.c: the state N -> infinity (section 5) of the
 * flat punch with rounded edges, dimensionless (C2, C3), A = P-bar - Q-bar:
 *   p_inf = pi-bar(x, c*) + A/(pi sqrt(c*^2 - x^2))   (5.1) with C2
 *   q_inf = A/(pi sqrt(c*^2 - x^2))                   (5.4)
 *   sigma_inf                                          (5.6), from (4.10)
 *   (1 - gamma) w_inf(x) = f(a) - f(x) - int_{-c}^{c} p_inf(t) ln|(a-t)/(x-t)| dt
 *                                                     (5.7)
 * a_inf from w_inf(c*) = 0, and the removed volume (1 - gamma) W_inf (one
 * side) = int_{c*}^{a_inf} (1 - gamma) w_inf dx.
 *
 * The fw_asym_* functions take no gamma, kappa or k_t: the paper (section 5)
 * states that the asymptotic stresses, a_inf and the removed volume do not
 * depend on the third body, and in (5.7) gamma only divides w_inf; so the
 * gamma-independence is built into the interface and cannot be tested here.
 * It is tested instead in the Hertz limit d = 0, where everything has a
 * closed form.
 *
 * The independent reference is GSL quadrature of (5.1)-(5.7) themselves; the
 * even form int_0^c p_inf(t) ln|(a^2 - t^2)/(x^2 - t^2)| dt is integrated in
 * t = c sin(th), where p_inf dt = [pi-bar(c sin th, c) c cos th + A/pi] dth
 * has no singularity. Quadrature: epsrel QREL = 1e-12, tolerance 2 abserr
 * (an estimate, not a bound) plus stated rounding allowances. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"

/* ------------------------------------------------------------ helpers */

/* Integrals of functions with inverse-square-root end singularities at +-c
 * (p_inf, q_inf): the pieces touching an end go to GSL qaws with the weight
 * (t - lo)^(-1/2) or (hi - t)^(-1/2) and the integrand g(t) sqrt(t - lo)
 * (resp. sqrt(hi - t)), which is bounded and smooth since the library forms
 * sqrt((c - t)(c + t)) with c - t exact for the t given; interior pieces
 * are plain qags. x = NAN: int g; otherwise int g(t)/(t - x) (x outside
 * the piece). */
typedef struct {
  fn1 g;
  void *par;
  double x, lo, hi;
  int slo, shi;
} sepiece;

static double sepiece_value(double t, void *p) {
  const sepiece *s = p;
  /* qaws (Clenshaw-Curtis) samples the end points themselves, where the
   * library's value is infinite: take the bounded factor one ulp inside,
   * which is its limit to O(eps) */
  if (s->slo && t == s->lo) t = nextafter(t, s->hi);
  if (s->shi && t == s->hi) t = nextafter(t, s->lo);
  double v = s->g(t, s->par);
  if (s->slo) v *= sqrt(t - s->lo);
  if (s->shi) v *= sqrt(s->hi - t);
  if (!isnan(s->x)) v /= t - s->x;
  return v;
}

static double se_piece(fn1 g, void *par, double lo, double hi, int slo,
                       int shi, double x, double *err) {
  sepiece s = {g, par, x, lo, hi, slo, shi};
  gsl_function F = {sepiece_value, &s};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(QLIMIT);
  double r = NAN;
  int st;
  if (slo || shi) {
    gsl_integration_qaws_table *tb =
        gsl_integration_qaws_table_alloc(slo ? -0.5 : 0.0, shi ? -0.5 : 0.0, 0, 0);
    st = gsl_integration_qaws(&F, lo, hi, tb, QREL * qabs_scale, QREL, QLIMIT,
                              w, &r, err);
    gsl_integration_qaws_table_free(tb);
  } else {
    st = gsl_integration_qags(&F, lo, hi, QREL * qabs_scale, QREL, QLIMIT, w,
                              &r, err);
  }
  gsl_integration_workspace_free(w);
  assert_int_equal(st, GSL_SUCCESS);
  return r;
}

/* int over the sorted breakpoints br[0..n-1] (br[0] = -c or 0, br[n-1] = c;
 * the ends listed in sing_lo / sing_hi are singular) of g(t)/(t - x)
 * (principal value if x is inside) or of g (x = NAN). A piece touching both
 * singular ends is split in the middle. */
static double se_integral(fn1 g, void *par, const double *br0, int n0,
                          int sing_lo, double x, double *err) {
  double br[16];
  int n = 0;
  for (int k = 0; k < n0; k++) br[n++] = br0[k];
  double res = 0, e;
  *err = 0;
  if (!isnan(x) && x > br[0] && x < br[n - 1]) {
    /* window around x inside one piece (or centred at a breakpoint) */
    double r;
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(QLIMIT);
    res = pv_window(g, par, br, n, x, w, &r, &e);
    gsl_integration_workspace_free(w);
    *err += e;
    /* insert x - r, x + r and drop breakpoints inside the window */
    double nb[18];
    int m = 0;
    for (int k = 0; k < n && br[k] < x - r; k++) nb[m++] = br[k];
    nb[m++] = x - r;
    int left_end = m - 1;
    nb[m++] = x + r;
    for (int k = 0; k < n; k++)
      if (br[k] > x + r) nb[m++] = br[k];
    for (int k = 0; k + 1 < m; k++) {
      if (k == left_end) continue; /* the window */
      int slo = k == 0 && sing_lo, shi = k + 2 == m;
      res += se_piece(g, par, nb[k], nb[k + 1], slo, shi, x, &e);
      *err += e;
    }
    return res;
  }
  for (int k = 0; k + 1 < n; k++) {
    int slo = k == 0 && sing_lo, shi = k + 2 == n;
    if (slo && shi) {
      double mid = 0.5 * (br[k] + br[k + 1]);
      res += se_piece(g, par, br[k], mid, 1, 0, x, &e);
      *err += e;
      res += se_piece(g, par, mid, br[k + 1], 0, 1, x, &e);
      *err += e;
    } else {
      res += se_piece(g, par, br[k], br[k + 1], slo, shi, x, &e);
      *err += e;
    }
  }
  return res;
}

/* (7.1), R = 1, written out here */
static double f71(double x, double d) {
  double u = fabs(x) - d;
  return u > 0 ? 0.5 * u * u : 0.0;
}
static double df71(double x, double d) {
  if (x < -d) return x + d;
  if (x < d) return 0.0;
  return x - d;
}

typedef struct {
  double P, Q, d, c, A;
} acase;

static acase make_case(double P, double Q, double d) {
  char msg[FW_MSG_LEN];
  acase s = {P, Q, d, NAN, P - Q};
  assert_int_equal(fw_stick_solve(Q, d, &s.c, msg), FW_OK);
  return s;
}

/* the paper's two cases, the Hertz case and an O(1) one */
static acase paper_case(int k) {
  const double Qs[2] = {0.31e-5, 0.788e-6};
  return make_case(0.631e-5, Qs[k], 0.002);
}

/* ---- (5.7) by quadrature */
typedef struct {
  const acase *s;
  double a, x;
  int kind; /* 0: p_inf ln|(a^2-t^2)/(x^2-t^2)|, 1: p_inf 2a/(a^2-t^2) */
} wq;

static double wq_integrand(double th, void *par) {
  const wq *w = par;
  const acase *s = w->s;
  double t = s->c * sin(th), ct = s->c * cos(th);
  /* p_inf dt in th: pi-bar (library, tested in test_profile) and the load
   * term A/pi written out here */
  double pdt = fw_punch_pressure(t, s->c, s->d) * ct + s->A / M_PI;
  double a2t2 = (w->a - t) * (w->a + t);
  if (w->kind == 1) return pdt * 2 * w->a / a2t2;
  /* x^2 - t^2, as (c cos th)^2 when x = c (no cancellation) */
  double x2t2 = w->x == s->c ? ct * ct : (w->x - t) * (w->x + t);
  if (x2t2 == 0.0) return 0.0; /* the endpoint th = pi/2, never sampled */
  return pdt * log(fabs(a2t2 / x2t2));
}

static double pinf_integral(const acase *s, double a, double x, int kind,
                            double *err) {
  wq w = {s, a, x, kind};
  double thd = asin(s->d / s->c);
  double pts[3] = {0.0, thd, M_PI / 2};
  if (s->d > 0) return quad(wq_integrand, &w, pts, 3, err);
  double p2[2] = {0.0, M_PI / 2};
  return quad(wq_integrand, &w, p2, 2, err);
}

/* (1 - gamma) w_inf(x) by (5.7) */
static double w_by_quadrature(const acase *s, double a, double x, double *err) {
  return f71(a, s->d) - f71(x, s->d) - pinf_integral(s, a, x, 0, err);
}

/* a_inf satisfies w_inf(c*) = 0 with w_inf from (5.7) by quadrature.
 * Tolerance on the residual: 2 abserr; the root is bracketed to 4 eps a, so
 * |w'(a)| 4 eps a with w'(a) = f'(a) - int p_inf 2a/(a^2-t^2) (quadrature);
 * the library's Phi has terms of size <= a^2 cancelling at the root, which
 * moves the root by <= 8 eps (a^2 + c^2)/|w'(a)|, i.e. the residual by
 * 8 eps (a^2 + c^2); and this test's own f(a) - f(c) - I rounds to 4 eps
 * (f(a) + |I|). */
static void test_ainf_root_of_57(void **state) {
  (void)state;
  acase cases[5] = {paper_case(0), paper_case(1), make_case(0.631e-5, 0.31e-5, 0.0),
                    make_case(1.0, 0.4, 0.3), make_case(1.0, 0.9, 0.5)};
  for (int k = 0; k < 5; k++) {
    acase *s = &cases[k];
    char msg[FW_MSG_LEN];
    double a, W;
    assert_int_equal(fw_asym_solve(s->P, s->Q, s->d, s->c, &a, &W, msg), FW_OK);
    assert_true(a > s->c);
    qabs_scale = a * a;
    double e1, e2;
    double I = pinf_integral(s, a, s->c, 0, &e1);
    double w = f71(a, s->d) - f71(s->c, s->d) - I;
    double wp = df71(a, s->d) - pinf_integral(s, a, s->c, 1, &e2);
    double tol = 2 * e1 + fabs(wp) * 4 * FW_EPS * a +
                 8 * FW_EPS * (a * a + s->c * s->c) +
                 4 * FW_EPS * (f71(a, s->d) + fabs(I));
    assert_close(w, 0.0, 0, tol);
    /* the condition is not vacuous: w(c*) moves by w'(a) da; a 1e-9 relative
     * change of a must be visible far above the tolerance */
    assert_true(fabs(wp) * 1e-9 * a > 100 * tol);
    /* w'(a) > 0 at the root from below: Phi' < 0 near c*, increasing; so
     * w(c*; a) crosses zero upwards */
    assert_true(wp > 0);
    qabs_scale = 0.0;
  }
}

/* W_removed_inf = int_{c*}^{a_inf} w_inf by nested quadrature of (5.7), and
 * fw_asym_wear_removed(x) equals the quadrature profile.
 * Profile tolerance: 2 abserr + the library's Phi(a) - Phi(x) cancellation,
 * 8 eps (a^2 + c^2), + the root error |w'(a)| 4 eps a.
 * Volume tolerance: outer 2 abserr + (a - c) 2 max inner abserr, + the
 * library's difference of primitives [x^3/3 - d x^2/2 - M - A k] whose terms
 * are <= a^3 + c^3 in size: 8 eps (a^3 + c^3); the root error does not enter
 * at first order (dW/da = w(a) = 0). */
typedef struct {
  const acase *s;
  double a, maxerr;
} wvol;
static double wvol_integrand(double x, void *par) {
  wvol *v = par;
  double e, w = w_by_quadrature(v->s, v->a, x, &e);
  if (e > v->maxerr) v->maxerr = e;
  return w;
}

static void test_wear_profile_and_volume(void **state) {
  (void)state;
  acase cases[4] = {paper_case(0), paper_case(1), make_case(1.0, 0.4, 0.3),
                    make_case(0.631e-5, 0.788e-6, 0.0)};
  for (int k = 0; k < 4; k++) {
    acase *s = &cases[k];
    char msg[FW_MSG_LEN];
    double a, W;
    assert_int_equal(fw_asym_solve(s->P, s->Q, s->d, s->c, &a, &W, msg), FW_OK);
    qabs_scale = a * a;
    double e2;
    double wp = df71(a, s->d) - pinf_integral(s, a, s->c, 1, &e2);
    double wmax = 0;
    for (int i = 1; i < 10; i++) {
      double x = s->c + (a - s->c) * i / 10.0, e;
      double w = w_by_quadrature(s, a, x, &e);
      wmax = fmax(wmax, w);
      double tol = 2 * e + 8 * FW_EPS * (a * a + s->c * s->c) +
                   fabs(wp) * 4 * FW_EPS * a;
      assert_close(fw_asym_wear_removed(x, s->P, s->Q, s->d, s->c, a), w, 0, tol);
      /* even in x */
      assert_close(fw_asym_wear_removed(-x, s->P, s->Q, s->d, s->c, a), w, 0, tol);
      assert_true(w > 0); /* material is removed everywhere in the slip zone */
    }
    /* zero in the stick zone and beyond a_inf */
    assert_true(fw_asym_wear_removed(0.5 * s->c, s->P, s->Q, s->d, s->c, a) == 0);
    assert_true(fw_asym_wear_removed(1.01 * a, s->P, s->Q, s->d, s->c, a) == 0);
    /* volume */
    wvol v = {s, a, 0.0};
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(QLIMIT);
    gsl_function F = {wvol_integrand, &v};
    double Wq, eW;
    int st = gsl_integration_qags(&F, s->c, a, 0.0, 1e-10, QLIMIT, ws, &Wq, &eW);
    gsl_integration_workspace_free(ws);
    assert_int_equal(st, GSL_SUCCESS);
    double tol = 2 * eW + (a - s->c) * 2 * v.maxerr +
                 8 * FW_EPS * (a * a * a + s->c * s->c * s->c);
    assert_close(W, Wq, 0, tol);
    assert_true(tol < 1e-8 * W); /* a meaningful check */
    qabs_scale = 0.0;
  }
}

/* The paper (section 7, Fig. 2): the smaller Q-bar (the larger Q*), the
 * larger a_inf and the removed volume; the contact widens beyond a(0). */
static void test_ainf_trend_with_Q(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  double a0, ai[2], Wi[2];
  assert_int_equal(fw_halfwidth_solve(0.631e-5, 0.002, &a0, msg), FW_OK);
  for (int k = 0; k < 2; k++) {
    acase s = paper_case(k);
    assert_int_equal(fw_asym_solve(s.P, s.Q, s.d, s.c, &ai[k], &Wi[k], msg), FW_OK);
    assert_true(ai[k] > a0);
  }
  assert_true(ai[1] > ai[0]); /* Q-bar = 0.788e-6 < 0.31e-5 */
  assert_true(Wi[1] > Wi[0]);
  /* Q-bar = P-bar (Q* = 0) and Q* / (mu P) below 1e-4: refused, named */
  const double ratios[2] = {0.0, 0.5e-4};
  for (int k = 0; k < 2; k++) {
    acase s = make_case(0.631e-5, 0.631e-5 * (1 - ratios[k]), 0.002);
    double a, W;
    assert_int_equal(fw_asym_solve(s.P, s.Q, s.d, s.c, &a, &W, msg),
                     FW_ERR_DOMAIN);
    assert_non_null(strstr(msg, "Q*/(mu P)"));
  }
}

/* p_inf: int_0^{c*} p_inf = P-bar/2 (load), and the contact equation
 * PV int_{-c}^{c} p_inf(t)/(x - t) dt = f'(x) in |x| < c* (the 1/sqrt part
 * has zero Hilbert transform inside). In t, with GSL qaws taking the 1/sqrt
 * ends (se_integral above).
 * Tolerances: 2 abserr + the root error of c* (4 eps relative, kappa <= 3
 * for the load) + 64 eps pscale * 40 for the Hilbert transform (as in
 * test_profile.c, pscale = the regular part's maximum). */
typedef struct { const acase *s; } pin;
static double pinf_of(double t, void *par) {
  const acase *s = ((const pin *)par)->s;
  return fw_asym_pressure(t, s->P, s->Q, s->d, s->c);
}
static double qinf_of(double t, void *par) {
  const acase *s = ((const pin *)par)->s;
  return fw_asym_shear(t, s->P, s->Q, s->c);
}

static int breaks(const acase *s, double *br) {
  int n = 0;
  br[n++] = -s->c;
  if (s->d > 0) { br[n++] = -s->d; br[n++] = s->d; }
  br[n++] = s->c;
  return n;
}

static void test_pinf_load_and_contact_equation(void **state) {
  (void)state;
  acase cases[4] = {paper_case(0), paper_case(1), make_case(1.0, 0.4, 0.3),
                    make_case(1.0, 0.4, 0.0)};
  for (int k = 0; k < 4; k++) {
    acase *s = &cases[k];
    pin pp = {s};
    double br[4], err;
    int n = breaks(s, br);
    double half = s->d > 0 ? se_integral(pinf_of, &pp, (double[]){0, s->d, s->c}, 3, 0, NAN, &err)
                           : se_integral(pinf_of, &pp, (double[]){0, s->c}, 2, 0, NAN, &err);
    assert_close(half, s->P / 2, 16 * FW_EPS, 2 * err);
    double pscale = fw_punch_pressure(0, s->c, s->d) + s->A / (M_PI * s->c);
    qabs_scale = pscale;
    const double xs[] = {0.0, 0.5 * s->d, s->d, 0.5 * (s->c + s->d),
                         -0.8 * s->c, 0.97 * s->c};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i];
      double H = -se_integral(pinf_of, &pp, br, n, 1, x, &err);
      assert_close(H, df71(x, s->d), 0, 2 * err + 64 * FW_EPS * pscale * 40);
    }
    qabs_scale = 0.0;
  }
}

/* q_inf (5.4): int_0^{c*} q_inf = A/2 (5.3) and zero Hilbert transform in
 * |x| < c* (5.2); sigma_inf (5.6) against (4.10) with q_inf by quadrature,
 * outside (where p = 0) and inside (where the Hilbert part vanishes and
 * sigma = -p_inf); tensile (> 0) on the trailing side x < -c*. The scale of
 * the Hilbert part is A/c (the size of q_inf away from the ends). */
static void test_qinf_and_sigma_inf(void **state) {
  (void)state;
  const double mu = 0.4;
  acase cases[4] = {paper_case(0), paper_case(1), make_case(1.0, 0.4, 0.3),
                    make_case(1.0, 0.4, 0.0)};
  for (int k = 0; k < 4; k++) {
    acase *s = &cases[k];
    pin pp = {s};
    double err, br[2] = {-s->c, s->c};
    double half = se_integral(qinf_of, &pp, (double[]){0, s->c}, 2, 0, NAN, &err);
    /* the closed form: 2 roundings; the integral is exactly A/2 */
    assert_close(half, s->A / 2, 4 * FW_EPS, 2 * err);
    double qs = s->A / (M_PI * s->c);
    qabs_scale = qs;
    const double xin[] = {0.0, 0.3 * s->c, -0.6 * s->c, 0.95 * s->c};
    for (int i = 0; i < 4; i++) {
      double H = se_integral(qinf_of, &pp, br, 2, 1, xin[i], &err);
      assert_close(H, 0.0, 0, 2 * err + 64 * FW_EPS * qs * 40);
      double want = -fw_asym_pressure(xin[i], s->P, s->Q, s->d, s->c) +
                    mu * (2 / M_PI) * H;
      assert_close(fw_asym_sigma(xin[i], s->P, s->Q, s->d, s->c, mu), want,
                   4 * FW_EPS, mu * (2 / M_PI) * (2 * err + 64 * FW_EPS * qs * 40));
    }
    const double xout[] = {1.001 * s->c, 1.1 * s->c, 2.0 * s->c, -1.05 * s->c,
                           -3.0 * s->c, 10 * s->c};
    for (int i = 0; i < 6; i++) {
      double x = xout[i];
      double H = se_integral(qinf_of, &pp, br, 2, 1, x, &err);
      double want = mu * (2 / M_PI) * H;
      /* 4 eps for the closed form (x^2 - c^2 formed as (|x| - c)(|x| + c)) */
      assert_close(fw_asym_sigma(x, s->P, s->Q, s->d, s->c, mu), want,
                   4 * FW_EPS, mu * (2 / M_PI) * 2 * err);
      if (x < 0) assert_true(fw_asym_sigma(x, s->P, s->Q, s->d, s->c, mu) > 0);
    }
    qabs_scale = 0.0;
  }
}

/* Hertz limit d = 0, everything in closed form (c*^2 = 2 Q-bar):
 *   p_inf = sqrt(c^2 - x^2)/pi + A/(pi sqrt(c^2 - x^2)),
 * and from (5.7) with the Hertz outer transform F = x - sqrt(x^2 - c^2):
 *   w_inf(c) = 0  <=>  int_c^a [sqrt(x^2-c^2) - A/sqrt(x^2-c^2)] dx = 0
 *   <=>  c^2 (sinh 2u - 2u)/4 = A u,  a = c cosh u;  with c^2 = 2Q-bar and
 *   v = 2u:  sinh(v)/v = P-bar/Q-bar,
 *   (1 - gamma) W_inf = int_c^a (Phi(a) - Phi(x)) dx = int_c^a x Phi'(x) dx
 *                     = k^3/3 - A k,  k = c sinh(v/2) = sqrt(a^2 - c^2),
 *   with Phi' = sqrt(x^2 - c^2) - A/sqrt(x^2 - c^2) (integration by parts,
 *   Phi(a) = Phi(c)).
 * v is found here by GSL's Brent solver on sinh(v)/v - P/Q (independent of
 * the library). Tolerances: a: 8 eps a (two brackets) + the library's Phi
 * noise 8 eps (a^2 + c^2) over |Phi'(a)| = |k - A/k|; W: the difference of
 * primitives of size <= a^3 + c^3, 8 eps (a^3 + c^3), plus the same for the
 * closed form here (k^3/3 - A k: 4 eps (k^3 + A k)). Restricted to
 * A/Q-bar >= 0.01 (Q* / (mu P) >= 0.0099): see the report for Q* -> 0, where
 * the library's differences lose all accuracy. */
static double sinhc_gap(double v, void *par) {
  double r = *(const double *)par;
  double s = v < 1e-3 ? 1 + v * v / 6 * (1 + v * v / 20) : sinh(v) / v;
  return s - r;
}

static void test_hertz_limit(void **state) {
  (void)state;
  char msg[FW_MSG_LEN];
  const double PQ[][2] = {{0.631e-5, 0.788e-6}, {0.631e-5, 0.31e-5},
                          {1.0, 0.5},           {1.0, 1.0 / 1.1},
                          {1.0, 1.0 / 1.01}};
  for (size_t i = 0; i < sizeof PQ / sizeof *PQ; i++) {
    acase s = make_case(PQ[i][0], PQ[i][1], 0.0);
    double c = s.c, A = s.A;
    /* p_inf pointwise; 6 eps: two terms of ~4 roundings each, same sign */
    for (int j = -9; j <= 9; j++) {
      double x = c * j / 10.0;
      double r = sqrt((c - x) * (c + x));
      assert_close(fw_asym_pressure(x, s.P, s.Q, 0.0, c), r / M_PI + A / (M_PI * r),
                   6 * FW_EPS, 0);
    }
    double r = s.P / s.Q, v;
    gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_function F = {sinhc_gap, &r};
    assert_int_equal(gsl_root_fsolver_set(rs, &F, 1e-8, 50.0), GSL_SUCCESS);
    for (int it = 0; it < 200; it++) {
      assert_int_equal(gsl_root_fsolver_iterate(rs), GSL_SUCCESS);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(rs),
                                 gsl_root_fsolver_x_upper(rs), 0,
                                 2 * FW_EPS) == GSL_SUCCESS)
        break;
    }
    v = gsl_root_fsolver_root(rs);
    gsl_root_fsolver_free(rs);
    double a_ex = c * cosh(v / 2), k = c * sinh(v / 2);
    double W_ex = k * k * k / 3 - A * k;
    double a, W;
    assert_int_equal(fw_asym_solve(s.P, s.Q, 0.0, c, &a, &W, msg), FW_OK);
    double phip = fabs(k - A / k);
    /* the v root itself: 2 eps relative in v moves a by c sinh(v/2) v eps */
    double tol_a = 8 * FW_EPS * a + 8 * FW_EPS * (a * a + c * c) / phip +
                   2 * FW_EPS * v * k;
    assert_close(a, a_ex, 0, tol_a);
    assert_close(W, W_ex, 0,
                 8 * FW_EPS * (a * a * a + c * c * c) +
                     4 * FW_EPS * (k * k * k + A * k) +
                     /* dW/da = 0 at the root; the v error enters W_ex via
                      * dW/dk = k^2 - A = k phip */
                     k * phip * 2 * FW_EPS * v * k);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ainf_root_of_57),
      cmocka_unit_test(test_wear_profile_and_volume),
      cmocka_unit_test(test_ainf_trend_with_Q),
      cmocka_unit_test(test_pinf_load_and_contact_equation),
      cmocka_unit_test(test_qinf_and_sigma_inf),
      cmocka_unit_test(test_hertz_limit),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
