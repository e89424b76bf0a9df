/* Unit tests of contact.c: the discrete contact problem (6.2) with the load
 * condition, solved by Newton in (p, a).
 *
 * Independent references: the closed-form half-width equations (README
 * correction 4; evaluated here in long double), the Hertz limit d = 0
 * (a(0)^2 = 2 P-bar, c*^2 = 2 Q-bar, p = sqrt(a^2 - x^2)/pi), the closed-form
 * initial pressure pi-bar(x, a0) (C1; profile.c, itself tested against
 * quadrature in test_profile.c), mesh refinement (observed orders from
 * n = 50, 100, 200, 400), and the load balance int_0^a p dx = P-bar/2
 * computed here by the trapezoid rule, which is exact for the piecewise-
 * linear pressure.
 *
 * Newton tolerance: the solver stops when the largest update of (p, a), in
 * units scaled by a(0) (p and a of order 1), is <= 1e-12, or stagnates below
 * 1e-8 (chord steps reuse an older Jacobian, so the load row, linear in p,
 * is met to the size of the remaining Newton error, not to rounding). The
 * scaled half-load is P-bar/(2 a0^2) = 0.126 here, so one Newton tolerance
 * (1e-12 absolute in the scaled units) is 8e-12 relative: the tests allow
 * LOAD_RTOL = 1e-11 relative, about one Newton tolerance. Measured: 1e-15 at
 * N = 0, worst 2.0e-12 over a run. */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define LOAD_RTOL 1e-11
#define CAP 8192

static double xs_buf[CAP], ps_buf[CAP];

/* Left side of the half-width equation (C4), long double. */
static long double halfwidth_lhs(long double a, long double d) {
  return a * a * acosl(d / a) - d * sqrtl(a * a - d * d);
}

static fw_case *make(double Q, double d, int n) {
  fw_params *p = fwt_paper_params(Q, 0, n, FW_SCHEME_TRAPEZOID);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_D_BAR, d), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

/* ------------------------------------------------------------ closed forms */

/* FW_SCALAR_A0 and FW_SCALAR_C_STAR solve the half-width equations of C4
 * (a^2 acos(d/a) - d sqrt(a^2 - d^2) = pi P-bar, the same with Q-bar for
 * c*). The root is bracketed to 4 eps relative, so the residual relative to
 * the right side is below 4 eps times the relative slope a f'/f =
 * 2 a^2 acos(d/a)/f (computed here: 2 for Hertz, up to about 10 when c*
 * nears d) plus the rounding of the data: tolerance (8 a f'/f + 16) eps. */
static void test_closed_form_half_widths(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO};
  const double ds[3] = {FWT_D_BAR, 0.0, 0.004};
  for (int iq = 0; iq < 2; iq++)
    for (int id = 0; id < 3; id++) {
      fw_case *c = make(Qs[iq], ds[id], 40);
      double a0, cs;
      assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &a0), FW_OK);
      assert_int_equal(fw_get_stick_half_width(c, &cs), FW_OK);
      const double load[2] = {FWT_P_BAR, Qs[iq]}, root[2] = {a0, cs};
      for (int k = 0; k < 2; k++) {
        long double a = root[k], d = ds[id], rhs = M_PI * (long double)load[k];
        long double res = halfwidth_lhs(a, d) - rhs;
        double slope = (double)(2 * a * a * acosl(d / a) / rhs);
        assert_close((double)(res / rhs), 0.0, 0, (8 * slope + 16) * FW_EPS);
      }
      assert_true(cs > ds[id] && cs < a0); /* c* outside the flat part (7.2) */
      fw_case_destroy(c);
    }
}

/* d = 0 is the Hertz cylinder: a(0)^2 = 2 P-bar, c*^2 = 2 Q-bar and the
 * Mindlin-Cattaneo ratio c* / a(0) = sqrt(Q-bar/P-bar) = sqrt(1 - Q* / (mu P)).
 * The roots are bracketed to 4 eps: tolerance 8 eps. */
static void test_hertz_half_widths(void **state) {
  (void)state;
  const double Qs[3] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO, 0.5 * FWT_P_BAR};
  for (int iq = 0; iq < 3; iq++) {
    fw_case *c = make(Qs[iq], 0.0, 40);
    double a0, cs;
    assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &a0), FW_OK);
    assert_int_equal(fw_get_stick_half_width(c, &cs), FW_OK);
    assert_close(a0, sqrt(2 * FWT_P_BAR), 8 * FW_EPS, 0);
    assert_close(cs, sqrt(2 * Qs[iq]), 8 * FW_EPS, 0);
    assert_close(cs / a0, sqrt(Qs[iq] / FWT_P_BAR), 16 * FW_EPS, 0);
    fw_case_destroy(c);
  }
}

/* ------------------------------------------------------------ convergence */

#define NMESH 4
static const int MESHES[NMESH] = {50, 100, 200, 400};
#define NSAMPLE 721

/* Relative a(0) error of the discrete solver, and the largest pressure error
 * at NSAMPLE points of [0, 0.9 a0] relative to the closed-form p(0). */
static void initial_errors(double d, int n, double *ea, double *ep) {
  fw_case *c = make(FWT_Q_BAR_HI, d, n);
  double a0, a0d;
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &a0), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0_DISCRETE, &a0d), FW_OK);
  double N = -1, a = -1;
  assert_int_equal(fw_get_cycles(c, &N), FW_OK);
  assert_int_equal(fw_get_half_width(c, &a), FW_OK);
  assert_true(N == 0 && a == a0d); /* the N = 0 state is the discrete a(0) */
  *ea = fabs(a0d - a0) / a0;
  double x[NSAMPLE], p[NSAMPLE], p0 = fw_punch_pressure(0, a0, d), e = 0;
  for (int i = 0; i < NSAMPLE; i++) x[i] = 0.9 * a0 * i / (NSAMPLE - 1.0);
  assert_int_equal(fw_get_pressure(c, NSAMPLE, x, p), FW_OK);
  for (int i = 0; i < NSAMPLE; i++)
    e = fmax(e, fabs(p[i] - fw_punch_pressure(x[i], a0, d)));
  *ep = e / p0;
  fw_case_destroy(c);
}

static void report(const char *what, const double *e) {
  print_message("%s:", what);
  for (int k = 0; k < NMESH; k++) print_message(" n=%d %.3e", MESHES[k], e[k]);
  print_message("  orders");
  for (int k = 0; k + 1 < NMESH; k++)
    print_message(" %.2f", fwt_order(e[k], e[k + 1], 2.0));
  print_message("\n");
}

static void orders_within(const double *e, double lo, double hi) {
  for (int k = 0; k + 1 < NMESH; k++) {
    double q = fwt_order(e[k], e[k + 1], 2.0);
    if (!(q >= lo && q <= hi))
      print_error("order %.3f between n = %d and %d outside [%g, %g]\n", q,
                  MESHES[k], MESHES[k + 1], lo, hi);
    assert_true(q >= lo && q <= hi);
  }
}

/* The paper's punch (d = 0.002): the discrete a(0) (FW_SCALAR_A0_DISCRETE)
 * against FW_SCALAR_A0, and p(x, 0) against pi-bar(x, a0) at interior points
 * x <= 0.9 a0, for n = 50, 100, 200, 400.
 *
 * Measured a(0) errors: 2.32e-4, 6.47e-5, 1.71e-5, 4.51e-6 (orders 1.84,
 * 1.92, 1.93). The edge element [b, a] of the initial contact is half the
 * graded mesh's last element inside a(0) (fw_disc_b), which shrinks like
 * 1/n^2, so a(0) converges at second order, the most linear elements give
 * (the edge element of half the travel spacing it had before gave first
 * order: 5.67e-4, 2.74e-4, 1.36e-4, 6.70e-5). Asserted: orders in
 * [1.7, 2.5] and each error below 1.5 x the measured one.
 *
 * Measured p errors (of p(0)): 1.52e-2, 7.59e-3, 3.72e-3, 1.84e-3 (order
 * 1.0), largest just beside x = d, where dp/dx has a log singularity the
 * unrefined mesh at d resolves at first order. Asserted: orders in
 * [0.8, 2.5] and each error below 1.5 x the measured one. */
static void test_initial_contact_converges(void **state) {
  (void)state;
  const double ea_meas[NMESH] = {2.32e-4, 6.47e-5, 1.71e-5, 4.51e-6};
  const double ep_meas[NMESH] = {1.52e-2, 7.59e-3, 3.72e-3, 1.84e-3};
  double ea[NMESH], ep[NMESH];
  for (int k = 0; k < NMESH; k++)
    initial_errors(FWT_D_BAR, MESHES[k], &ea[k], &ep[k]);
  report("a(0) relative error (d = 0.002)", ea);
  report("p(x,0) error / p(0)  (d = 0.002)", ep);
  for (int k = 0; k < NMESH; k++) {
    assert_true(ea[k] <= 1.5 * ea_meas[k]);
    assert_true(ep[k] <= 1.5 * ep_meas[k]);
  }
  orders_within(ea, 1.7, 2.5);
  orders_within(ep, 0.8, 2.5);
}

/* The Hertz limit d = 0: p(x, 0) against sqrt(a0^2 - x^2)/pi (a0^2 = 2 P-bar
 * in closed form) and the discrete a(0) against a0.
 * Measured a(0) errors: 2.55e-4, 7.54e-5, 2.06e-5, 5.28e-6 (orders 1.76,
 * 1.87, 1.96; second order, the edge element as above): orders in
 * [1.7, 2.5], errors below 1.5 x measured.
 * The Hertz pressure is analytic inside the contact, so the interior error
 * is second order: measured 8.68e-4, 2.60e-4, 6.48e-5, 1.60e-5 (orders 1.74,
 * 2.00, 2.02; pre-asymptotic at n = 50): orders in [1.5, 2.5], errors below
 * 1.5 x measured. */
static void test_hertz_initial_contact(void **state) {
  (void)state;
  const double ea_meas[NMESH] = {2.55e-4, 7.54e-5, 2.06e-5, 5.28e-6};
  const double ep_meas[NMESH] = {8.68e-4, 2.60e-4, 6.48e-5, 1.60e-5};
  double ea[NMESH], ep[NMESH];
  for (int k = 0; k < NMESH; k++) {
    fw_case *c = make(FWT_Q_BAR_HI, 0.0, MESHES[k]);
    double a0 = sqrt(2 * FWT_P_BAR), a0d;
    assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0_DISCRETE, &a0d), FW_OK);
    ea[k] = fabs(a0d - a0) / a0;
    double x[NSAMPLE], p[NSAMPLE], e = 0;
    for (int i = 0; i < NSAMPLE; i++) x[i] = 0.9 * a0 * i / (NSAMPLE - 1.0);
    assert_int_equal(fw_get_pressure(c, NSAMPLE, x, p), FW_OK);
    for (int i = 0; i < NSAMPLE; i++)
      e = fmax(e, fabs(p[i] - sqrt(a0 * a0 - x[i] * x[i]) / M_PI));
    ep[k] = e / (a0 / M_PI);
    fw_case_destroy(c);
  }
  report("a(0) relative error (Hertz)", ea);
  report("p(x,0) error / p(0)  (Hertz)", ep);
  for (int k = 0; k < NMESH; k++) {
    assert_true(ea[k] <= 1.5 * ea_meas[k]);
    assert_true(ep[k] <= 1.5 * ep_meas[k]);
  }
  orders_within(ea, 1.7, 2.5);
  orders_within(ep, 1.5, 2.5);
}

/* ------------------------------------------------------------ load balance */

/* The load balance at N = 0 on coarse and fine meshes, both Q, d = 0.002
 * and the Hertz case: int_0^a p dx = P-bar/2 to LOAD_RTOL (see top). */
static void test_load_balance_initial(void **state) {
  (void)state;
  const int ns[4] = {16, 40, 100, 400};
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO}, ds[2] = {FWT_D_BAR, 0};
  for (int i = 0; i < 4; i++)
    for (int iq = 0; iq < 2; iq++)
      for (int id = 0; id < 2; id++) {
        fw_case *c = make(Qs[iq], ds[id], ns[i]);
        double L = fwt_load_half(c, CAP, xs_buf, ps_buf);
        assert_close(L, 0.5 * FWT_P_BAR, LOAD_RTOL, 0);
        fw_case_destroy(c);
      }
}

/* One run shared by the two "every step" tests: the paper's case (Q_bar =
 * 0.31e-5, gamma = 0.5, n = 200), 2000 cycles of fw_step_cycle, then BDF2
 * blocks dN = max(1, 0.02 N) to N = 1e6; the load is recorded after every
 * accepted step, from the solver's raw nodal state and from the getters. */
#define RUN_NODES 200
typedef struct {
  int steps, rejections, status;
  double max_raw, max_getter_unclipped, max_getter;
  double N_first_bad, err_at_bad, pmin_rel_at_bad, pmin_rel_min;
  int unclipped_steps;
} run_stats;
static run_stats RS;

static int record(fw_case *c, void *ctx) {
  run_stats *r = ctx;
  r->steps++;
  const double half = 0.5 * FWT_P_BAR;
  /* raw: the solver's nodal pressures on its nodes (fw_disc.h), in
   * scaled units; the dimensionless load is a0^2 times the scaled one */
  const fw_fields *s = c->integ.cur;
  double *t = xs_buf, *v = ps_buf, raw = 0;
  fw_fields_nodes(&c->disc, s, t);
  fw_fields_values(s, s->p, s->pb, 0.0, v);
  for (int j = 0; j <= s->m; j++) raw += 0.5 * (v[j] + v[j + 1]) * (t[j + 1] - t[j]);
  raw *= c->a0 * c->a0;
  r->max_raw = fmax(r->max_raw, fabs(raw - half) / half);
  double g = fwt_load_half(c, CAP, xs_buf, ps_buf), pmin, pmax, N;
  fw_get_scalar(c, FW_SCALAR_P_MIN_RAW, &pmin);
  fw_get_scalar(c, FW_SCALAR_P_MAX, &pmax);
  fw_get_cycles(c, &N);
  double eg = fabs(g - half) / half;
  if (!(eg <= r->max_getter)) r->max_getter = eg; /* also catches NaN */
  if (pmin == 0) {
    r->unclipped_steps++;
    if (!(eg <= r->max_getter_unclipped)) r->max_getter_unclipped = eg;
  }
  r->pmin_rel_min = fmin(r->pmin_rel_min, pmin / pmax);
  if (!(eg <= LOAD_RTOL) && r->N_first_bad < 0) {
    r->N_first_bad = N;
    r->err_at_bad = eg;
    r->pmin_rel_at_bad = pmin / pmax;
  }
  return 0;
}

static int run_setup(void **state) {
  (void)state;
  memset(&RS, 0, sizeof RS);
  RS.N_first_bad = -1;
  fw_case *c = fwt_paper_case(FWT_Q_BAR_HI, 0.5, RUN_NODES, FW_SCHEME_BDF2);
  if (!c) return -1;
  for (int k = 0; k < 2000 && !RS.status; k++) {
    RS.status = fw_step_cycle(c);
    if (!RS.status) record(c, &RS);
  }
  if (!RS.status)
    RS.status = fwt_run_blocks(c, 1e6, 0.02, 8, &RS.rejections, record, &RS);
  fw_case_destroy(c);
  return 0;
}

/* The solver conserves the load after every one of the 2000 cycles and 310
 * blocks: the raw nodal pressure integrates to P-bar/2 to LOAD_RTOL
 * (measured worst 2.0e-12), and so does the getters' pressure whenever
 * nothing was clipped (FW_SCALAR_P_MIN_RAW = 0). */
static void test_load_balance_raw_every_step(void **state) {
  (void)state;
  assert_int_equal(RS.status, FW_OK);
  assert_true(RS.steps > 2300); /* 2000 cycles, then about 310 blocks */
  print_message("raw load: worst %.3g relative over %d steps; getter load "
                "where unclipped (%d steps): worst %.3g\n",
                RS.max_raw, RS.steps, RS.unclipped_steps,
                RS.max_getter_unclipped);
  assert_true(RS.max_raw <= LOAD_RTOL);
  assert_true(RS.unclipped_steps > 0);
  assert_true(RS.max_getter_unclipped <= LOAD_RTOL);
}

/* The pressure the getters hand out is clipped at 0 (fretwear.h), so their
 * load differs from P-bar/2 exactly by the clipped undershoot. Over the run
 * the raw pressure never goes below -1e-4 of the peak (measured -1.9e-5,
 * only near steady state, next to the singularity; during running-in the
 * edge node b once went to -8 % and was clipped silently), and the getters'
 * load stays within 1e-5 relative (measured 1.2e-6, at N = 2.4e5). */
static void test_load_balance_getter_every_step(void **state) {
  (void)state;
  assert_int_equal(RS.status, FW_OK);
  print_message("getter load off by at most %.3g (relative), first beyond "
                "LOAD_RTOL at N = %g; most negative p_min_raw / p_max %.3g\n",
                RS.max_getter, RS.N_first_bad, RS.pmin_rel_min);
  assert_true(RS.pmin_rel_min >= -1e-4);
  assert_true(RS.max_getter <= 1e-5);
}

int main(void) {
  const struct CMUnitTest closed[] = {
      cmocka_unit_test(test_closed_form_half_widths),
      cmocka_unit_test(test_hertz_half_widths),
      cmocka_unit_test(test_initial_contact_converges),
      cmocka_unit_test(test_hertz_initial_contact),
      cmocka_unit_test(test_load_balance_initial),
  };
  const struct CMUnitTest evolution[] = {
      cmocka_unit_test(test_load_balance_raw_every_step),
      cmocka_unit_test(test_load_balance_getter_every_step),
  };
  int failed = cmocka_run_group_tests_name("contact_closed_forms", closed,
                                           NULL, NULL);
  failed += cmocka_run_group_tests_name("contact_evolution", evolution,
                                        run_setup, NULL);
  return failed;
}
