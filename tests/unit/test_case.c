/* Unit tests of a case (case_create.c, case_step.c, case_results.c): the evolution of the paper's case towards the
 * asymptotic state, the asymptotic closed forms, the getters' contracts
 * (NULL handles, NULL arrays, non-finite x, clipping, sigma_xx and mu),
 * fw_strerror and the version.
 *
 * Independent references:
 *  - the asymptotic state (5.1)-(5.7) checked by conservation laws computed
 *    here with GSL quadrature: int_0^{c*} p_inf = P-bar/2,
 *    int_0^{c*} q_inf = (P-bar - Q-bar)/2, (1 - gamma) int w_inf = W_removed_inf,
 *    and the Hertz closed form of p_inf for d = 0;
 *  - the numerical evolution (BDF2 blocks dN = max(1, 0.02 N) to N = 1e6,
 *    n = 200) against those closed forms, with tolerances from the
 *    discretisation error measured at n = 200 and n = 400;
 *  - the paper's claims (section 7) and the known behaviour of the solution: running-in
 *    takes about 1e5 cycles for gamma = 0 and twice as long for gamma = 0.5
 *    (gamma acts as a time scale 1/(1 - gamma)); a_inf and the removed
 *    volume do not depend on gamma;
 *  - the far field of the surface stress: for |x| >> a,
 *    sigma-bar(x) -> -(2 mu/pi) (P-bar - Q-bar)/x (the total shear Q*). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define CAP 8192
#define MU 0.8
/* mesh of the evolution runs; -DNODES=400 measures the second mesh */
#ifndef NODES
#define NODES 200
#endif

static fw_case *make(double Q, double gamma, double d, int n, int mu) {
  fw_params *p = fwt_paper_params(Q, gamma, n, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_D_BAR, d), FW_OK);
  if (mu) assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

/* ------------------------------------------------------------ quadrature */

typedef struct {
  fw_case *c;
  fw_field f;
  double cs; /* c*, for the substitution x = c* sin(theta) */
} qpar;

/* field at x = c* sin(theta), times dx/dtheta: smooth for p_inf, q_inf */
static double theta_integrand(double th, void *v) {
  qpar *q = v;
  double x = q->cs * sin(th), r = NAN;
  int st = fw_get_asymptotic_field(q->c, q->f, 1, &x, &r);
  return st ? NAN : r * q->cs * cos(th);
}

static double field_at(double x, void *v) {
  qpar *q = v;
  double r = NAN;
  return fw_get_asymptotic_field(q->c, q->f, 1, &x, &r) ? NAN : r;
}

/* GSL adaptive quadrature to epsrel 1e-11; returns the integral, *err the
 * estimate. */
static double integrate(double (*f)(double, void *), void *par, double lo,
                        double hi, double *err) {
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  gsl_function F = {f, par};
  double r = NAN;
  int st = gsl_integration_qags(&F, lo, hi, 0, 1e-11, 1000, w, &r, err);
  gsl_integration_workspace_free(w);
  assert_int_equal(st, GSL_SUCCESS);
  return r;
}

/* ------------------------------------------------------------ asymptotics */

/* The closed forms of the asymptotic state carry the loads and the volume:
 * int_0^{c*} p_inf = P-bar/2, int_0^{c*} q_inf = (P-bar - Q-bar)/2,
 * (1 - gamma) int_{c*}^{a_inf} w_inf = FW_SCALAR_W_REMOVED_INF, and
 * FW_SCALAR_W_INF = int w_inf. p_inf and q_inf vanish in the slip zones,
 * w_inf vanishes at a_inf and is positive on (c*, a_inf) and 0 inside.
 * Tolerance 1e-10 relative: the quadrature is asked for 1e-11 (its error
 * estimates are below 1e-13 relative here). Both Q, d = 0.002 and d = 0,
 * gamma = 0 and 0.5. */
static void test_asymptotic_closed_forms_conserve(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO}, ds[2] = {FWT_D_BAR, 0.0};
  for (int iq = 0; iq < 2; iq++)
    for (int id = 0; id < 2; id++)
      for (int g = 0; g < 2; g++) {
        double gamma = 0.5 * g, err;
        fw_case *c = make(Qs[iq], gamma, ds[id], 40, 1);
        double cs = fwt_scalar(c, FW_SCALAR_C_STAR), ainf = fwt_scalar(c, FW_SCALAR_A_INF);
        qpar q = {c, FW_FIELD_PRESSURE, cs};
        double Ip = integrate(theta_integrand, &q, 0, M_PI / 2, &err);
        assert_close(Ip, 0.5 * FWT_P_BAR, 1e-10, 0);
        q.f = FW_FIELD_SHEAR;
        double Iq = integrate(theta_integrand, &q, 0, M_PI / 2, &err);
        assert_close(Iq, 0.5 * (FWT_P_BAR - Qs[iq]), 1e-10, 0);
        q.f = FW_FIELD_WEAR;
        double Iw = integrate(field_at, &q, cs, ainf, &err);
        assert_close((1 - gamma) * Iw, fwt_scalar(c, FW_SCALAR_W_REMOVED_INF), 1e-10, 0);
        assert_close(Iw, fwt_scalar(c, FW_SCALAR_W_INF), 1e-10, 0);
        /* vanishing where they should, positive wear in between */
        double x[4] = {cs * (1 + 1e-12), 0.5 * (cs + ainf), ainf, 2 * ainf}, v[4];
        assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, 4, x, v), FW_OK);
        for (int k = 0; k < 4; k++) assert_true(v[k] == 0.0);
        assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SHEAR, 4, x, v), FW_OK);
        for (int k = 0; k < 4; k++) assert_true(v[k] == 0.0);
        assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_WEAR, 4, x, v), FW_OK);
        /* w_inf is continuous with a finite slope at a_inf: the rounding of
         * x into the library's units (an ulp) leaves at most ~1e-16 of it */
        assert_true(v[1] > 0 && fabs(v[2]) <= 1e-12 * v[1] && v[3] == 0);
        double xin[3] = {0, 0.5 * cs, cs * (1 - 1e-12)};
        assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_WEAR, 3, xin, v), FW_OK);
        for (int k = 0; k < 3; k++) assert_true(v[k] == 0.0);
        assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SLIP, 3, xin, v), FW_OK);
        for (int k = 0; k < 3; k++) assert_true(v[k] == 0.0);
        fw_case_destroy(c);
      }
}

/* d = 0: p_inf = sqrt(c*^2 - x^2)/pi + (P-bar - Q-bar)/(pi sqrt(c*^2 - x^2))
 * ((5.1) with the Hertz pressure of half-width c*), to 64 eps of the value
 * (a few roundings, amplified by the cancellation 1 - x^2/c*^2 only at
 * x -> c*, not sampled). */
static void test_asymptotic_pressure_hertz(void **state) {
  (void)state;
  fw_case *c = make(FWT_Q_BAR_HI, 0, 0.0, 40, 0);
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  for (int i = 0; i < 100; i++) {
    double x = 0.99 * cs * i / 100.0, v, r = sqrt((cs - x) * (cs + x));
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, 1, &x, &v), FW_OK);
    assert_close(v, r / M_PI + (FWT_P_BAR - FWT_Q_BAR_HI) / (M_PI * r),
                 64 * FW_EPS, 0);
  }
  fw_case_destroy(c);
}

/* The closed-form asymptotic state does not depend on gamma, kappa or k_t
 * (section 5): a_inf, W_removed_inf, and p_inf, q_inf, sigma_inf,
 * (1 - gamma) w_inf at many points agree (to 4 eps: the library evaluates
 * them without gamma; the wear is divided by 1 - gamma and multiplied back
 * here, two roundings) for gamma = 0, 0.5, 0.9 and other kappa, k_t. */
static void test_asymptotic_independent_of_gamma(void **state) {
  (void)state;
  const double gam[3] = {0, 0.5, 0.9};
  fw_case *c[3];
  for (int g = 0; g < 3; g++) {
    fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, gam[g], 40, FW_SCHEME_BDF2);
    assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
    assert_int_equal(fw_params_set(p, FW_KAPPA_BAR, 3.0 * g), FW_OK);
    assert_int_equal(fw_params_set(p, FW_KT_BAR, 0.1 + g), FW_OK);
    c[g] = fwt_case_of(p);
    assert_non_null(c[g]);
  }
  double ainf = fwt_scalar(c[0], FW_SCALAR_A_INF), cs = fwt_scalar(c[0], FW_SCALAR_C_STAR);
  double x[200];
  for (int i = 0; i < 200; i++) x[i] = -1.2 * ainf + 2.4 * ainf * (i + 0.37) / 200;
  for (int i = 0; i < 200; i++) assert_true(fabs(fabs(x[i]) - cs) > 1e-6 * cs);
  for (int g = 1; g < 3; g++) {
    assert_close(fwt_scalar(c[g], FW_SCALAR_A_INF), ainf, 4 * FW_EPS, 0);
    assert_close(fwt_scalar(c[g], FW_SCALAR_W_REMOVED_INF),
                 fwt_scalar(c[0], FW_SCALAR_W_REMOVED_INF), 4 * FW_EPS, 0);
    const fw_field f[4] = {FW_FIELD_PRESSURE, FW_FIELD_SHEAR,
                           FW_FIELD_SIGMA_XX, FW_FIELD_WEAR};
    for (int k = 0; k < 4; k++) {
      double v0[200], v1[200];
      assert_int_equal(fw_get_asymptotic_field(c[0], f[k], 200, x, v0), FW_OK);
      assert_int_equal(fw_get_asymptotic_field(c[g], f[k], 200, x, v1), FW_OK);
      for (int i = 0; i < 200; i++) {
        double got = f[k] == FW_FIELD_WEAR ? (1 - gam[g]) * v1[i] : v1[i];
        assert_close(got, v0[i], 4 * FW_EPS, 0);
      }
    }
  }
  for (int g = 0; g < 3; g++) fw_case_destroy(c[g]);
}

/* p_inf and q_inf are unbounded at x = +-c*, where fretwear.h promises
 * FW_ERR_DOMAIN (no +inf); x = +-c* as fw_get_stick_half_width reports it,
 * for 40 loads Q_bar = k P_bar/41 with d = 0.002 and d = 0 (the paper's two
 * Q_bar are among the values where the round trip happens to be exact).
 * (Found: the side of c* used to be decided after scaling x, which can move
 * it by an ulp; 26 of the 75 cases returned FW_OK with p_inf = 0 or a huge
 * finite value. case_results.c now decides in the caller's units.) */
static void test_asymptotic_domain_at_c_star(void **state) {
  (void)state;
  int tried = 0, missed = 0;
  double first_Q = 0, first_v = 0;
  for (int k = 1; k <= 40; k++)
    for (int id = 0; id < 2; id++) {
      double Q = FWT_P_BAR * k / 41.0;
      fw_params *p = fwt_paper_params(Q, 0, 60, FW_SCHEME_BDF2);
      assert_non_null(p);
      assert_int_equal(fw_params_set(p, FW_D_BAR, id ? 0.0 : FWT_D_BAR), FW_OK);
      assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
      fw_case *c = NULL;
      int st = fw_case_create(p, &c);
      fw_params_destroy(p);
      if (st == FW_ERR_MESH) continue; /* slip zone thinner than the mesh */
      assert_int_equal(st, FW_OK);
      tried++;
      double cs = fwt_scalar(c, FW_SCALAR_C_STAR), x[2] = {cs, -cs};
      int ok = 1;
      for (int j = 0; j < 2; j++)
        for (int f = 0; f < 2; f++) {
          double v = -1;
          st = fw_get_asymptotic_field(c, f ? FW_FIELD_SHEAR : FW_FIELD_PRESSURE,
                                       1, &x[j], &v);
          if (st != FW_ERR_DOMAIN && ok) {
            ok = 0;
            if (!missed) first_Q = Q, first_v = v;
          }
          if (st == FW_ERR_DOMAIN) assert_true(strlen(fw_case_errmsg(c)) > 0);
        }
      missed += !ok;
      fw_case_destroy(c);
    }
  print_message("FW_ERR_DOMAIN missed at the reported +-c* in %d of %d cases\n",
                missed, tried);
  if (missed)
    print_error("first: Q_bar = %.6g gave FW_OK with p_inf or q_inf = %.6g\n",
                first_Q, first_v);
  assert_true(tried > 60);
  assert_int_equal(missed, 0);
}

/* ------------------------------------------------------------ evolution */

#define NPROF 2001
typedef struct {
  double Q, gamma;
  int status, rejections, steps;
  double a0d, ainf, Wrinf, cs, a0;
  double N1;     /* first N with |a - a_inf| <= 1 % of |a_inf - a(0)| */
  double a, Wr;  /* at N = 1e6 */
  double pmin_rel_min; /* most negative FW_SCALAR_P_MIN_RAW / P_MAX */
  double p_negative;   /* most negative getter pressure seen */
  int clipped_steps;
  double x[NPROF], p[NPROF], w[NPROF], sig[NPROF];
} evo;
static evo RUNS[4]; /* (Q hi, g 0), (Q hi, g 0.5), (Q lo, g 0), (Q lo, g 0.5) */

/* After every step: the running-in time, and a scan of the getter pressure
 * on NPROF points of [-1.1 a_inf, 1.1 a_inf] plus all the nodes. */
static int evo_hook(fw_case *c, void *ctx) {
  evo *e = ctx;
  static double xn[CAP], pn[CAP], ps[NPROF];
  e->steps++;
  double a = fwt_scalar(c, FW_SCALAR_A), N = fwt_scalar(c, FW_SCALAR_N);
  if (e->N1 < 0 && fabs(a - e->ainf) <= 0.01 * fabs(e->ainf - e->a0d)) e->N1 = N;
  double pmin = fwt_scalar(c, FW_SCALAR_P_MIN_RAW), pmax = fwt_scalar(c, FW_SCALAR_P_MAX);
  e->pmin_rel_min = fmin(e->pmin_rel_min, pmin / pmax);
  if (pmin < 0) e->clipped_steps++;
  size_t nn;
  if (fw_get_nodes(c, CAP, xn, &nn) || nn > CAP) return -1;
  if (fw_get_pressure(c, nn, xn, pn)) return -1;
  if (fw_get_pressure(c, NPROF, e->x, ps)) return -1;
  for (size_t j = 0; j < nn; j++) e->p_negative = fmin(e->p_negative, pn[j]);
  for (int i = 0; i < NPROF; i++) e->p_negative = fmin(e->p_negative, ps[i]);
  return 0;
}

static int evo_setup(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO};
  for (int k = 0; k < 4; k++) {
    evo *e = &RUNS[k];
    memset(e, 0, sizeof *e);
    e->Q = Qs[k / 2];
    e->gamma = 0.5 * (k % 2);
    e->N1 = -1;
    e->pmin_rel_min = HUGE_VAL;
    e->p_negative = HUGE_VAL;
    fw_params *p = fwt_paper_params(e->Q, e->gamma, NODES, FW_SCHEME_BDF2);
    if (!p || fw_params_set(p, FW_MU, MU)) return -1;
    fw_case *c = fwt_case_of(p);
    if (!c) return -1;
    fw_get_scalar(c, FW_SCALAR_A0_DISCRETE, &e->a0d);
    fw_get_scalar(c, FW_SCALAR_A0, &e->a0);
    fw_get_scalar(c, FW_SCALAR_A_INF, &e->ainf);
    fw_get_scalar(c, FW_SCALAR_W_REMOVED_INF, &e->Wrinf);
    fw_get_scalar(c, FW_SCALAR_C_STAR, &e->cs);
    for (int i = 0; i < NPROF; i++)
      e->x[i] = 1.1 * e->ainf * (2.0 * i / (NPROF - 1.0) - 1.0);
    e->status = fwt_run_blocks(c, 1e6, 0.02, 8, &e->rejections, evo_hook, e);
    fw_get_scalar(c, FW_SCALAR_A, &e->a);
    fw_get_scalar(c, FW_SCALAR_W_REMOVED, &e->Wr);
    if (fw_get_pressure(c, NPROF, e->x, e->p) || fw_get_wear(c, NPROF, e->x, e->w) ||
        fw_get_sigma_xx(c, NPROF, e->x, e->sig))
      e->status = -1;
    fw_case_destroy(c);
  }
  return 0;
}

/* Profile errors at N = 1e6 against the asymptotic fields, at the points of
 * [-a_inf, a_inf] farther than 0.05 a(0) from +-c* (8 to 9 elements at
 * n = 100, about 20 at n = 200: the band where p_inf's 1/sqrt singularity
 * is resolved), relative to the largest |asymptotic value| there. */
static void profile_errors(const evo *e, double *ep, double *ew, double *es) {
  fw_case *c = make(e->Q, e->gamma, FWT_D_BAR, 40, 1); /* closed forms only */
  double dp = 0, dw = 0, ds = 0, mp = 0, mw = 0, ms = 0;
  for (int i = 0; i < NPROF; i++) {
    double x = e->x[i], pi, wi, si;
    if (fabs(x) > e->ainf || fabs(fabs(x) - e->cs) < 0.05 * e->a0) continue;
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, 1, &x, &pi), FW_OK);
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_WEAR, 1, &x, &wi), FW_OK);
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SIGMA_XX, 1, &x, &si), FW_OK);
    dp = fmax(dp, fabs(e->p[i] - pi));
    dw = fmax(dw, fabs(e->w[i] - wi));
    ds = fmax(ds, fabs(e->sig[i] - si));
    mp = fmax(mp, fabs(pi));
    mw = fmax(mw, fabs(wi));
    ms = fmax(ms, fabs(si));
  }
  fw_case_destroy(c);
  *ep = dp / mp;
  *ew = dw / mw;
  *es = ds / ms;
}

static void runs_completed(void) {
  for (int k = 0; k < 4; k++) {
    if (RUNS[k].status)
      print_error("run Q_bar %g gamma %g stopped: status %d\n", RUNS[k].Q,
                  RUNS[k].gamma, RUNS[k].status);
    assert_int_equal(RUNS[k].status, FW_OK);
  }
}

/* At N = 1e6 (BDF2 blocks dN = max(1, 0.02 N), n = 200) the state is the
 * asymptotic one: a -> a_inf, (1 - gamma) W -> W_removed_inf, p -> p_inf,
 * w -> w_inf, sigma_xx -> sigma_inf (5.6) away from +-c*.
 * Measured relative errors (worst over gamma = 0, 0.5) at n = 200, and at
 * n = 160 and 400 for the trend (same points, same run):
 *   Q_bar = 0.31e-5:  a 5.0e-5 (7.4e-5, 1.3e-5), W 1.6e-3 (2.3e-3, 4.2e-4),
 *                     p 2.0e-3 (2.6e-3, 9.8e-4), w 3.5e-3 (2.5e-3, 5.3e-4),
 *                     sigma 3.6e-3 (4.6e-3, 1.8e-3);
 *   Q_bar = 0.788e-6: a 6.1e-5 (1.0e-4, 1.8e-5), W 9.2e-4 (1.4e-3, 2.4e-4),
 *                     p 2.7e-3 (4.4e-3, 8.7e-4), w 2.1e-3 (2.7e-3, 1.9e-3),
 *                     sigma 6.7e-3 (5.7e-3, 1.3e-3).
 * a and W converge at second order (1.9 between n = 200 and 400): they are
 * discretisation errors, the transient left at N = 1e6 is smaller; p is
 * first order (largest beside x = d, where its slope is log-singular); w for
 * Q_bar = 0.788e-6 barely changes with n (the transient left at 1e6);
 * sigma depends on the edge (its cusp at -a). Tolerances: 2 x the n = 200
 * value, per Q. */
static void test_evolution_reaches_asymptotic_state(void **state) {
  (void)state;
  runs_completed();
  const double tol[2][5] = {{1.0e-4, 3.2e-3, 4.0e-3, 7.0e-3, 7.2e-3},
                            {1.2e-4, 1.8e-3, 5.4e-3, 4.2e-3, 1.34e-2}};
  for (int k = 0; k < 4; k++) {
    const evo *e = &RUNS[k];
    double ea = fabs(e->a - e->ainf) / e->ainf, eW = fabs(e->Wr - e->Wrinf) / e->Wrinf;
    double ep, ew, es;
    profile_errors(e, &ep, &ew, &es);
    print_message("Q_bar %.3g gamma %.1f: steps %d (rejections %d), a %.3g, "
                  "(1-gamma) W %.3g, p %.3g, w %.3g, sigma %.3g\n",
                  e->Q, e->gamma, e->steps, e->rejections, ea, eW, ep, ew, es);
    const double *t = tol[k / 2];
    assert_true(ea <= t[0]);
    assert_true(eW <= t[1]);
    assert_true(ep <= t[2]);
    assert_true(ew <= t[3]);
    assert_true(es <= t[4]);
    assert_true(e->a < e->ainf && e->a > e->a0d); /* it widened, from below */
  }
}

/* Running-in is faster with complete removal of the particles (section 7):
 * the cycles to come within 1 % of the total change a_inf - a(0) are fewer
 * for gamma = 0 than for 0.5, and (known behaviour of the solution) about 1e5 for
 * gamma = 0 and longer by 1/(1 - gamma) = 2 for gamma = 0.5. Measured: 1.086e5
 * and 2.172e5 (Q_bar = 0.31e-5), 9.45e4 and 1.891e5 (0.788e-6), ratios 2.000.
 * Asserted: N1(gamma = 0) in [5e4, 2e5] and the ratio in [1.8, 2.2] (the
 * blocks are 2 % of N, so N1 is known to 2 %; the third-body terms, 1e-3 of
 * the terms they modify, shift it less). */
static void test_running_in_faster_without_third_body(void **state) {
  (void)state;
  runs_completed();
  for (int iq = 0; iq < 2; iq++) {
    const evo *g0 = &RUNS[2 * iq], *g5 = &RUNS[2 * iq + 1];
    print_message("Q_bar %.3g: N(1 %%) = %.4g (gamma 0), %.4g (gamma 0.5), "
                  "ratio %.3f\n", g0->Q, g0->N1, g5->N1, g5->N1 / g0->N1);
    assert_true(g0->N1 > 0 && g5->N1 > 0);
    assert_true(g0->N1 < g5->N1);
    assert_true(g0->N1 >= 5e4 && g0->N1 <= 2e5);
    assert_true(g5->N1 / g0->N1 >= 1.8 && g5->N1 / g0->N1 <= 2.2);
  }
}

/* The numerical asymptotic a(N) and removed volume (1 - gamma) W(N) at
 * N = 1e6 do not depend on gamma (section 5). The two runs share the
 * discretisation; what is left is the transient of the slower gamma = 0.5
 * run and the path dependence of the discrete state (the active node set
 * follows a(N) with hysteresis). Measured at n = 200: 3e-10 (Q_bar =
 * 0.31e-5) and 3.9e-5 (0.788e-6) of the total change a_inf - a(0), 6e-12
 * and 6.2e-6 of W_removed_inf; at n = 160 up to 2.4e-5 and 9.7e-6; at
 * n = 400 below 2e-9 and 2e-11. Tolerance: 1e-4 of a_inf - a(0) and 2e-5 of
 * W_removed_inf (2 x the worst measured). */
static void test_asymptote_independent_of_gamma_numerically(void **state) {
  (void)state;
  runs_completed();
  for (int iq = 0; iq < 2; iq++) {
    const evo *g0 = &RUNS[2 * iq], *g5 = &RUNS[2 * iq + 1];
    assert_true(g0->ainf == g5->ainf && g0->Wrinf == g5->Wrinf);
    double da = fabs(g5->a - g0->a) / (g0->ainf - g0->a0d);
    double dW = fabs(g5->Wr - g0->Wr) / g0->Wrinf;
    print_message("Q_bar %.3g: a(gamma 0.5) - a(gamma 0) = %.3g of the "
                  "change, W removed %.3g\n", g0->Q, da, dW);
    assert_true(da <= 1e-4);
    assert_true(dW <= 2e-5);
  }
}

/* fw_get_pressure never hands out a negative pressure: after every step of
 * the four runs, at 2001 points of [-1.1 a_inf, 1.1 a_inf] and at every node
 * the getter gives p >= 0 (exactly: it clips), while FW_SCALAR_P_MIN_RAW was
 * negative at some steps, so the clipping was exercised (measured down to
 * -6 % of the peak at the moving edge node, n = 200). */
static void test_pressure_never_negative(void **state) {
  (void)state;
  runs_completed();
  int clipped = 0;
  for (int k = 0; k < 4; k++) {
    print_message("Q_bar %.3g gamma %.1f: min getter p %.3g, min raw p / p_max "
                  "%.3g, clipped at %d of %d steps\n", RUNS[k].Q, RUNS[k].gamma,
                  RUNS[k].p_negative, RUNS[k].pmin_rel_min,
                  RUNS[k].clipped_steps, RUNS[k].steps);
    assert_true(RUNS[k].p_negative >= 0.0);
    clipped += RUNS[k].clipped_steps;
  }
  assert_true(clipped > 0);
}

/* The wear getter is the wear the volume W integrates: 0 beyond a(N),
 * where the bodies never touched (the contact only widens), and its
 * integral over [c*, a(N)] W(N) itself. The getter interpolates linearly
 * between the fixed mesh nodes: the trapezoid rule on the state's nodes
 * (fw_get_nodes: the fixed nodes up to the last active one, then b, a) is
 * exact up to that last fixed node; the edge element, which may hold a
 * passive fixed node (not among the state's nodes), is sampled at 20001
 * points, where a kink costs at most (its slope jump) (h^2 / 8). */
static void test_wear_zero_beyond_edge(void **state) {
  (void)state;
  fw_case *c = fwt_paper_case(FWT_Q_BAR_HI, 0.5, 120, FW_SCHEME_BDF2);
  assert_non_null(c);
  assert_int_equal(fw_advance(c, 1e4), FW_OK);
  double a = fwt_scalar(c, FW_SCALAR_A), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  double ainf = fwt_scalar(c, FW_SCALAR_A_INF), W = fwt_scalar(c, FW_SCALAR_W);
  enum { NO = 200, NCAP = 400, NT = 20001 };
  double x[NCAP], w[NCAP];
  for (int i = 0; i < NO; i++) x[i] = a + (1.2 * ainf - a) * (i + 1.0) / NO;
  assert_int_equal(fw_get_wear(c, NO, x, w), FW_OK);
  for (int i = 0; i < NO; i++) assert_true(w[i] == 0.0);
  size_t n = 0;
  assert_int_equal(fw_get_nodes(c, NCAP, x, &n), FW_OK);
  assert_true(n <= NCAP && n >= 3);
  size_t k0 = 0, kl = n - 3; /* c*, and the last active fixed node */
  while (x[k0] < cs) k0++;
  assert_true(x[k0] == cs && kl > k0);
  assert_int_equal(fw_get_wear(c, n, x, w), FW_OK);
  double Wq = 0;
  for (size_t j = k0; j < kl; j++) Wq += 0.5 * (w[j] + w[j + 1]) * (x[j + 1] - x[j]);
  static double xt[NT], wt[NT];
  for (int i = 0; i < NT; i++) xt[i] = x[kl] + (a - x[kl]) * i / (NT - 1.0);
  xt[NT - 1] = nextafter(a, 0.0);
  assert_int_equal(fw_get_wear(c, NT, xt, wt), FW_OK);
  for (int i = 0; i + 1 < NT; i++)
    Wq += 0.5 * (wt[i] + wt[i + 1]) * (xt[i + 1] - xt[i]);
  print_message("W(1e4) %.10g, by quadrature of the getter %.10g (%.2g)\n", W,
                Wq, Wq / W - 1);
  /* measured 7.5e-13 (Release and the sanitizer build alike) */
  assert_close(Wq, W, 1e-11, 0);
  fw_case_destroy(c);
}

/* BDF2 blocks dN = max(1, 0.02 N), halved and retried when refused as the
 * API advises (a refused block leaves the case unchanged), reach N = 1e6 on
 * every mesh n = 60, 80, 100, 120, 160, 200, both Q, gamma = 0, with a(1e6)
 * within the n-dependent discretisation error of a_inf (measured at most
 * 7.4e-4 relative, at n = 60; asserted 2e-3), and few refusals: measured at
 * most 1 per run, near steady state (a slip-zone pressure just past the
 * acceptance threshold); asserted at most 10. */
static void test_bdf2_blocks_reach_steady_state(void **state) {
  (void)state;
  const int ns[6] = {60, 80, 100, 120, 160, 200};
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO};
  for (int i = 0; i < 6; i++)
    for (int iq = 0; iq < 2; iq++) {
      fw_case *c = make(Qs[iq], 0, FWT_D_BAR, ns[i], 0);
      int rej = 0;
      int st = fwt_run_blocks(c, 1e6, 0.02, 30, &rej, NULL, NULL);
      double a = fwt_scalar(c, FW_SCALAR_A), ainf = fwt_scalar(c, FW_SCALAR_A_INF);
      print_message("n = %d, Q_bar = %.3g: status %d, %d refused, a/a_inf - 1 "
                    "= %.3g\n", ns[i], Qs[iq], st, rej, a / ainf - 1);
      assert_int_equal(st, FW_OK);
      assert_true(fabs(a / ainf - 1) <= 2e-3);
      assert_true(rej <= 10);
      fw_case_destroy(c);
    }
}

/* ------------------------------------------------------------ stresses */

/* sigma_xx needs mu: a dimensionless case without mu refuses it (and
 * sigma_inf) with FW_ERR_MISSING_PARAM and a message naming mu; the other
 * fields still work. */
static void test_sigma_needs_mu(void **state) {
  (void)state;
  fw_case *c = make(FWT_Q_BAR_HI, 0, FWT_D_BAR, 40, 0);
  double x[3] = {-0.003, 0, 0.01}, v[3] = {7, 7, 7};
  assert_int_equal(fw_get_sigma_xx(c, 3, x, v), FW_ERR_MISSING_PARAM);
  assert_non_null(strstr(fw_case_errmsg(c), "mu"));
  assert_int_equal(fw_get_field(c, FW_FIELD_SIGMA_XX, 3, x, v), FW_ERR_MISSING_PARAM);
  assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SIGMA_XX, 3, x, v),
                   FW_ERR_MISSING_PARAM);
  assert_non_null(strstr(fw_case_errmsg(c), "mu"));
  assert_int_equal(fw_get_pressure(c, 3, x, v), FW_OK);
  assert_int_equal(fw_get_shear(c, 3, x, v), FW_OK);
  fw_case_destroy(c);
}

/* Far from the contact the surface stress is that of a point force: the
 * Hilbert transform of q tends to -(total shear)/x, so
 * x sigma-bar(x) -> -(2 mu/pi) * 2 int_0^a q-bar dx, the integral taken from
 * the getters (trapezoid rule, exact for the piecewise-linear q), up to
 * O((a/x)^2) = 1e-6 at x = 1e3 a. Checked out to x = 1e30 a (the far-field
 * sum must not cancel); tolerance 1e-6 relative plus 1e3 eps for the
 * summation over ~100 nodes. */
static void test_sigma_far_field(void **state) {
  (void)state;
  fw_case *c = make(FWT_Q_BAR_HI, 0, FWT_D_BAR, 100, 1);
  size_t n = 0;
  assert_int_equal(fw_get_nodes(c, 0, NULL, &n), FW_OK);
  double *t = malloc(2 * n * sizeof *t), *q = t + n;
  assert_non_null(t);
  assert_int_equal(fw_get_nodes(c, n, t, &n), FW_OK);
  assert_int_equal(fw_get_shear(c, n, t, q), FW_OK);
  double Q = 0;
  for (size_t i = 0; i + 1 < n; i++) Q += (q[i] + q[i + 1]) * (t[i + 1] - t[i]);
  double a = fwt_scalar(c, FW_SCALAR_A), want = -(2 * MU / M_PI) * Q;
  for (double f = 1e3; f <= 1e30; f *= 1e3) {
    double x = -f * a, sg = 0;
    assert_int_equal(fw_get_sigma_xx(c, 1, &x, &sg), FW_OK);
    assert_close(x * sg, want, 1e-6 + 1e3 * FW_EPS, 0);
  }
  free(t);
  fw_case_destroy(c);
}

/* sigma_xx is defined on the whole line and finite: at the nodes (including
 * +-c* and +-a), at 2001 points of [-20 a, 20 a], at N = 0 and after 2e4
 * cycles. Far from the contact it is the field of the total shear Q* only:
 * sigma-bar(x) x -> -(2 mu/pi)(P-bar - Q-bar) (q is even, so the next term
 * is O((a/x)^2) = 2.5e-5 at x = 200 a). The discrete shear misses its total
 * by its discretisation error (test_slip.c: 9.6e-5 at n = 100, Q_bar =
 * 0.31e-5): tolerance 2e-4. And the peak tension is on the trailing side:
 * sigma(-x) > 0 > sigma(x) outside the contact. */
static void test_sigma_defined_everywhere(void **state) {
  (void)state;
  fw_case *c = make(FWT_Q_BAR_HI, 0, FWT_D_BAR, 100, 1);
  static double x[CAP], v[CAP];
  for (int pass = 0; pass < 2; pass++) {
    if (pass) assert_int_equal(fwt_run_blocks(c, 2e4, 0.02, 8, NULL, NULL, NULL), FW_OK);
    double a = fwt_scalar(c, FW_SCALAR_A);
    size_t nn;
    assert_int_equal(fw_get_nodes(c, CAP / 2, x, &nn), FW_OK);
    for (size_t j = 0; j < nn; j++) x[nn + j] = -x[j];
    assert_int_equal(fw_get_sigma_xx(c, 2 * nn, x, v), FW_OK);
    for (size_t j = 0; j < 2 * nn; j++) assert_true(isfinite(v[j]));
    for (int i = 0; i < 2001; i++) x[i] = 20 * a * (2.0 * i / 2000 - 1.0);
    assert_int_equal(fw_get_sigma_xx(c, 2001, x, v), FW_OK);
    for (int i = 0; i < 2001; i++) {
      assert_true(isfinite(v[i]));
      if (fabs(x[i]) > 1.01 * a) assert_true(x[i] < 0 ? v[i] > 0 : v[i] < 0);
    }
    double far[2] = {200 * a, -200 * a}, sf[2];
    assert_int_equal(fw_get_sigma_xx(c, 2, far, sf), FW_OK);
    double want = -(2 * MU / M_PI) * (FWT_P_BAR - FWT_Q_BAR_HI);
    assert_close(sf[0] * far[0], want, 2e-4, 0);
    assert_close(sf[1] * far[1], want, 2e-4, 0);
  }
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ API */

/* Every function that takes a handle returns FW_ERR_NULL for NULL (and does
 * not crash); the message getters return a text; destroy(NULL) is safe. */
static void test_null_handle_everywhere(void **state) {
  (void)state;
  double x[1] = {0}, v[1], s;
  size_t n;
  assert_int_equal(fw_step_cycle(NULL), FW_ERR_NULL);
  assert_int_equal(fw_step_block(NULL, 1), FW_ERR_NULL);
  for (int f = 0; f < 5; f++) {
    assert_int_equal(fw_get_field(NULL, (fw_field)f, 1, x, v), FW_ERR_NULL);
    assert_int_equal(fw_get_asymptotic_field(NULL, (fw_field)f, 1, x, v), FW_ERR_NULL);
  }
  assert_int_equal(fw_get_pressure(NULL, 1, x, v), FW_ERR_NULL);
  assert_int_equal(fw_get_shear(NULL, 1, x, v), FW_ERR_NULL);
  assert_int_equal(fw_get_slip(NULL, 1, x, v), FW_ERR_NULL);
  assert_int_equal(fw_get_wear(NULL, 1, x, v), FW_ERR_NULL);
  assert_int_equal(fw_get_sigma_xx(NULL, 1, x, v), FW_ERR_NULL);
  for (int k = 0; k < 14; k++)
    assert_int_equal(fw_get_scalar(NULL, (fw_scalar)k, &s), FW_ERR_NULL);
  assert_int_equal(fw_get_cycles(NULL, &s), FW_ERR_NULL);
  assert_int_equal(fw_get_half_width(NULL, &s), FW_ERR_NULL);
  assert_int_equal(fw_get_stick_half_width(NULL, &s), FW_ERR_NULL);
  assert_int_equal(fw_get_wear_volume(NULL, &s), FW_ERR_NULL);
  assert_int_equal(fw_get_removed_volume(NULL, &s), FW_ERR_NULL);
  assert_int_equal(fw_get_nodes(NULL, 1, x, &n), FW_ERR_NULL);
  assert_non_null(fw_case_errmsg(NULL));
  fw_case_destroy(NULL);
  fw_case *c = (fw_case *)&c;
  assert_int_equal(fw_case_create(NULL, &c), FW_ERR_NULL);
  assert_null(c);
}

/* Getters with NULL arrays (FW_ERR_NULL when n > 0, fine for n = 0), NULL
 * results, non-finite x (FW_ERR_BAD_ARGUMENT with a message naming the
 * value), unknown fields and scalars; none of it changes the state. */
static void test_getter_arguments(void **state) {
  (void)state;
  fw_case *c = make(FWT_Q_BAR_HI, 0, FWT_D_BAR, 40, 1);
  assert_int_equal(fw_step_block(c, 10), FW_OK);
  double a = fwt_scalar(c, FW_SCALAR_A), W = fwt_scalar(c, FW_SCALAR_W);
  double x[3] = {0, 1e-3, 2e-3}, v[3];
  for (int f = 0; f < 5; f++) {
    assert_int_equal(fw_get_field(c, (fw_field)f, 3, NULL, v), FW_ERR_NULL);
    assert_int_equal(fw_get_field(c, (fw_field)f, 3, x, NULL), FW_ERR_NULL);
    assert_int_equal(fw_get_field(c, (fw_field)f, 0, NULL, NULL), FW_OK);
    assert_int_equal(fw_get_asymptotic_field(c, (fw_field)f, 3, NULL, v), FW_ERR_NULL);
    assert_int_equal(fw_get_asymptotic_field(c, (fw_field)f, 0, NULL, NULL), FW_OK);
    const double bad[3] = {NAN, HUGE_VAL, -HUGE_VAL};
    for (int b = 0; b < 3; b++) {
      double xb[3] = {0, bad[b], 1e-3};
      assert_int_equal(fw_get_field(c, (fw_field)f, 3, xb, v), FW_ERR_BAD_ARGUMENT);
      const char *msg = fw_case_errmsg(c);
      assert_non_null(strstr(msg, "x[1]"));
      assert_true(strstr(msg, "nan") || strstr(msg, "inf"));
      assert_int_equal(fw_get_asymptotic_field(c, (fw_field)f, 3, xb, v),
                       FW_ERR_BAD_ARGUMENT);
    }
  }
  assert_int_equal(fw_get_field(c, (fw_field)5, 3, x, v), FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_field(c, (fw_field)-1, 3, x, v), FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_asymptotic_field(c, (fw_field)9, 3, x, v), FW_ERR_BAD_ARGUMENT);
  double s;
  assert_int_equal(fw_get_scalar(c, (fw_scalar)20, &s), FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_scalar(c, (fw_scalar)-1, &s), FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A, NULL), FW_ERR_NULL);
  assert_int_equal(fw_get_half_width(c, NULL), FW_ERR_NULL);
  size_t n = 0;
  assert_int_equal(fw_get_nodes(c, 0, NULL, NULL), FW_ERR_NULL);
  assert_int_equal(fw_get_nodes(c, 0, NULL, &n), FW_OK); /* count only */
  assert_true(n > 2);
  double xs[2] = {-1, -1};
  assert_int_equal(fw_get_nodes(c, 2, xs, &n), FW_OK); /* capped */
  assert_true(xs[0] == 0 && xs[1] > 0);
  assert_true(fwt_scalar(c, FW_SCALAR_A) == a && fwt_scalar(c, FW_SCALAR_W) == W);
  assert_int_equal(fw_step_block(c, 10), FW_OK); /* still usable */
  fw_case_destroy(c);
}

/* fw_strerror: a distinct, non-empty text for every code of the list, "success"
 * for FW_OK, and "unknown status" (never NULL) for codes not listed. */
static void test_strerror(void **state) {
  (void)state;
  const char *seen[FW_STATUS_END_];
  for (int k = 0; k < FW_STATUS_END_; k++) {
    const char *t = fw_strerror(k);
    assert_non_null(t);
    assert_true(strlen(t) > 0);
    assert_string_not_equal(t, "unknown status");
    for (int j = 0; j < k; j++) assert_string_not_equal(t, seen[j]);
    seen[k] = t;
  }
  assert_string_equal(fw_strerror(FW_OK), "success");
  const int unknown[] = {-1, FW_STATUS_END_, 99, -1000000};
  for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
    assert_non_null(fw_strerror(unknown[i]));
    assert_string_equal(fw_strerror(unknown[i]), "unknown status");
  }
  assert_int_equal(FW_STATUS_END_, 12); /* the list of fretwear.h: 0..11 */
}

/* The header's version macros describe the library linked. */
static void test_version(void **state) {
  (void)state;
  assert_int_equal(fw_version_number(), FW_VERSION_NUMBER);
  assert_int_equal(FW_VERSION_NUMBER,
                   10000 * FW_VERSION_MAJOR + 100 * FW_VERSION_MINOR + FW_VERSION_PATCH);
  char buf[64];
  snprintf(buf, sizeof buf, "%d.%d.%d", FW_VERSION_MAJOR, FW_VERSION_MINOR,
           FW_VERSION_PATCH);
  assert_string_equal(fw_version_string(), buf);
  assert_string_equal(FW_VERSION_STRING, buf);
}

int main(void) {
  const struct CMUnitTest closed[] = {
      cmocka_unit_test(test_asymptotic_closed_forms_conserve),
      cmocka_unit_test(test_asymptotic_pressure_hertz),
      cmocka_unit_test(test_asymptotic_independent_of_gamma),
      cmocka_unit_test(test_asymptotic_domain_at_c_star),
      cmocka_unit_test(test_sigma_needs_mu),
      cmocka_unit_test(test_sigma_defined_everywhere),
      cmocka_unit_test(test_sigma_far_field),
      cmocka_unit_test(test_null_handle_everywhere),
      cmocka_unit_test(test_getter_arguments),
      cmocka_unit_test(test_wear_zero_beyond_edge),
      cmocka_unit_test(test_strerror),
      cmocka_unit_test(test_version),
  };
  const struct CMUnitTest evolution[] = {
      cmocka_unit_test(test_evolution_reaches_asymptotic_state),
      cmocka_unit_test(test_running_in_faster_without_third_body),
      cmocka_unit_test(test_asymptote_independent_of_gamma_numerically),
      cmocka_unit_test(test_pressure_never_negative),
      cmocka_unit_test(test_bdf2_blocks_reach_steady_state),
  };
  int failed = cmocka_run_group_tests_name("case_closed_forms_and_api", closed,
                                           NULL, NULL);
  failed += cmocka_run_group_tests_name("case_evolution", evolution, evo_setup,
                                        NULL);
  return failed;
}
