/* fw_advance and fw_advance_to_steady_state (driver.c, control.c, steady.c), with the time-error
 * estimates of step_error.c: adaptive runs against the paper's scheme (one
 * cycle at a time, the trapezoid rule), the K_w N invariance, the steady
 * state against the closed-form asymptote, N = infinity, bad arguments, the
 * polish of the returned state against Newton to rounding. The paper's case
 * on n = 60 elements keeps the reference runs short. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "fw_case.h"
#include "fw_test_cases.h"
#include "fw_test_util.h"

#define NODES 60
#define N_REPORT 3
static const double REPORT[N_REPORT] = {100, 1000, 3000};

static fw_case *make(double Kw_factor, double rtol) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_LO, 0, NODES, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_KW_BAR, FWT_KW_BAR * Kw_factor), FW_OK);
  if (rtol > 0) assert_int_equal(fw_params_set(p, FW_RTOL, rtol), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

static double time_error(fw_case *c, fw_scalar key) {
  double e = NAN;
  assert_int_equal(fw_get_scalar_error(c, key, FW_ERROR_TIME, &e), FW_OK);
  assert_true(e >= 0 && isfinite(e));
  return e;
}

/* a and W of the paper's scheme at the report N (cycle by cycle). */
static void reference(double *a, double *W) {
  fw_case *c = make(1, 0);
  for (int k = 0, N = 0; k < N_REPORT; k++) {
    for (; N < REPORT[k]; N++) assert_int_equal(fw_step_cycle(c), FW_OK);
    a[k] = fwt_scalar(c, FW_SCALAR_A);
    W[k] = fwt_scalar(c, FW_SCALAR_W);
  }
  fw_case_destroy(c);
}

/* Adaptive runs meet their tolerance against the paper's scheme: the
 * relative errors of a(N) and W(N) stay below 3 rtol (measured: at most
 * 1.0 rtol here; 2.9 rtol at n = 200 to N = 1e5, bench/). The carried
 * estimate bounds the error of W within a factor 2 and is at most 10 rtol
 * of W (measured: estimate / error 0.9 to 6.8, estimate up to 4.9 rtol);
 * a's error, which the controller does not test (a is algebraic), is
 * bounded within 2x from N = 1000 on (measured: estimate / error 1.9 to
 * 18; the estimate sees the edge's discrete jumps too). */
static void test_meets_tolerance(void **state) {
  (void)state;
  double a_ref[N_REPORT], W_ref[N_REPORT];
  reference(a_ref, W_ref);
  const double rtols[] = {1e-3, 1e-4};
  for (int r = 0; r < 2; r++) {
    fw_case *c = make(1, rtols[r]);
    for (int k = 0; k < N_REPORT; k++) {
      assert_int_equal(fw_advance(c, REPORT[k]), FW_OK);
      assert_true(fwt_scalar(c, FW_SCALAR_N) == REPORT[k]); /* ends on N */
      double ea = fabs(fwt_scalar(c, FW_SCALAR_A) / a_ref[k] - 1);
      double eW = fabs(fwt_scalar(c, FW_SCALAR_W) / W_ref[k] - 1);
      double sa = time_error(c, FW_SCALAR_A) / a_ref[k];
      double sW = time_error(c, FW_SCALAR_W) / W_ref[k];
      printf("rtol %g N %g: a err %.2e est %.2e, W err %.2e est %.2e, "
             "steps %g rejected %g\n", rtols[r], REPORT[k], ea, sa, eW, sW,
             fwt_scalar(c, FW_SCALAR_STEPS), fwt_scalar(c, FW_SCALAR_REJECTED));
      assert_true(ea <= 3 * rtols[r]);
      assert_true(eW <= 3 * rtols[r]);
      assert_true(eW <= 2 * sW && sW <= 10 * rtols[r]);
      if (REPORT[k] >= 1000) assert_true(ea <= 2 * sa);
    }
    fw_case_destroy(c);
  }
}

/* Only K_w N matters (the wear rate scales with K_w): K_w x 1e3 over N/1e3
 * cycles and K_w x 1e-3 over 1e3 N give the same a and W to the tolerance
 * (relative 3 rtol), with a first block chosen from the wear rate. */
static void test_Kw_N_invariance(void **state) {
  (void)state;
  const double rtol = 1e-3, N = 3000, factor[2] = {1e3, 1e-3};
  fw_case *base = make(1, rtol);
  assert_int_equal(fw_advance(base, N), FW_OK);
  for (int f = 0; f < 2; f++) {
    fw_case *c = make(factor[f], rtol);
    assert_int_equal(fw_advance(c, N / factor[f]), FW_OK);
    double da = fwt_scalar(c, FW_SCALAR_A) / fwt_scalar(base, FW_SCALAR_A) - 1;
    double dW = fwt_scalar(c, FW_SCALAR_W) / fwt_scalar(base, FW_SCALAR_W) - 1;
    printf("K_w x %g: a %.2e, W %.2e, steps %g (base %g)\n", factor[f], da, dW,
           fwt_scalar(c, FW_SCALAR_STEPS), fwt_scalar(base, FW_SCALAR_STEPS));
    assert_true(fabs(da) <= 3 * rtol && fabs(dW) <= 3 * rtol);
    fw_case_destroy(c);
  }
  fw_case_destroy(base);
}

/* The running-in ends (a, W change < rtol over a decade of N); the state
 * there is the asymptote to the mesh error of a_inf at n = 60 (5.1e-4 for
 * this case, test_case) plus rtol, and before it is detected N_STEADY is a
 * domain error. */
static void test_steady_state(void **state) {
  (void)state;
  const double rtol = 1e-3;
  fw_case *c = make(1, rtol);
  double v;
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_N_STEADY, &v), FW_ERR_DOMAIN);
  assert_int_equal(fw_advance_to_steady_state(c, 1e9), FW_OK);
  double Ns = fwt_scalar(c, FW_SCALAR_N_STEADY), N = fwt_scalar(c, FW_SCALAR_N);
  double ea = fwt_scalar(c, FW_SCALAR_A) / fwt_scalar(c, FW_SCALAR_A_INF) - 1;
  double eW = fwt_scalar(c, FW_SCALAR_W) / fwt_scalar(c, FW_SCALAR_W_INF) - 1;
  printf("steady from N = %.3g (detected at %.3g): a/a_inf - 1 = %.2e, "
         "W/W_inf - 1 = %.2e, steps %g\n", Ns, N, ea, eW,
         fwt_scalar(c, FW_SCALAR_STEPS));
  assert_true(N >= 10 * Ns && N < 1e9);
  assert_true(fabs(ea) <= 5.1e-4 + rtol);
  /* the closed form's running-in time to 1 % is 9.5e4 cycles (paper
   * figures): to 1e-3 it ends later, and not orders of magnitude later */
  assert_true(Ns > 9.5e4 && Ns < 1e7);
  /* N_max reached first: no convergence, the case at N_max */
  fw_case *d = make(1, rtol);
  assert_int_equal(fw_advance_to_steady_state(d, 1e3), FW_ERR_NO_CONVERGENCE);
  assert_true(fwt_scalar(d, FW_SCALAR_N) == 1e3);
  assert_non_null(strstr(fw_case_errmsg(d), "N_max"));
  fw_case_destroy(d);
  fw_case_destroy(c);
}

/* N = infinity is the closed-form asymptote: the getters give a_inf, W_inf,
 * p_inf, w_inf; stepping is refused and the estimates are 0. */
static void test_infinity(void **state) {
  (void)state;
  fw_case *c = make(1, 0);
  assert_int_equal(fw_advance(c, 500), FW_OK);
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N) == HUGE_VAL);
  assert_true(fwt_scalar(c, FW_SCALAR_A) == fwt_scalar(c, FW_SCALAR_A_INF));
  assert_true(fwt_scalar(c, FW_SCALAR_W) == fwt_scalar(c, FW_SCALAR_W_INF));
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  double x[3] = {0, 0.5 * cs, 1.5 * cs}, p[3], pinf[3], e[3];
  for (int f = FW_FIELD_PRESSURE; f <= FW_FIELD_WEAR; f++) {
    assert_int_equal(fw_get_field(c, (fw_field)f, 3, x, p), FW_OK);
    assert_int_equal(fw_get_asymptotic_field(c, (fw_field)f, 3, x, pinf), FW_OK);
    for (int i = 0; i < 3; i++) assert_true(p[i] == pinf[i]);
  }
  assert_int_equal(fw_get_field_error(c, FW_FIELD_PRESSURE, FW_ERROR_TOTAL, 3,
                                      x, e), FW_OK);
  for (int i = 0; i < 3; i++) assert_true(e[i] == 0);
  assert_true(time_error(c, FW_SCALAR_A) == 0);
  assert_int_equal(fw_step_cycle(c), FW_ERR_DOMAIN);
  assert_int_equal(fw_step_block(c, 10), FW_ERR_DOMAIN);
  assert_int_equal(fw_advance(c, 1e9), FW_ERR_DOMAIN);
  assert_non_null(strstr(fw_case_errmsg(c), "infinity"));
  double pm;
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_P_MAX, &pm), FW_ERR_DOMAIN);
  fw_case_destroy(c);
}

/* Bad arguments: a status, a message naming the value, the case usable. */
static void test_bad_arguments(void **state) {
  (void)state;
  fw_case *c = make(1, 0);
  assert_int_equal(fw_advance(NULL, 10), FW_ERR_NULL);
  assert_int_equal(fw_advance_to_steady_state(NULL, 10), FW_ERR_NULL);
  assert_int_equal(fw_advance(c, 100), FW_OK);
  const double bad[3] = {NAN, 50, -HUGE_VAL};
  for (int i = 0; i < 3; i++) {
    assert_int_equal(fw_advance(c, bad[i]), FW_ERR_BAD_ARGUMENT);
    assert_non_null(strstr(fw_case_errmsg(c), "N_target"));
    /* NaN said in words, not as a comparison that NaN fails */
    assert_true((strstr(fw_case_errmsg(c), "not a number") != NULL) ==
                isnan(bad[i]));
    assert_true(fwt_scalar(c, FW_SCALAR_N) == 100);
  }
  assert_int_equal(fw_advance_to_steady_state(c, HUGE_VAL),
                   FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_advance(c, 100), FW_OK); /* N_target = N: nothing */
  assert_int_equal(fw_advance(c, 200), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N) == 200);
  fw_case_destroy(c);
}

/* The work counters: the initial contact's Newton iterations count, every
 * block adds at least one iteration, no more factorizations than
 * iterations, and a rejected block's work counts too. */
static void test_work_counters(void **state) {
  (void)state;
  fw_case *c = make(1, 1e-3);
  double it0 = fwt_scalar(c, FW_SCALAR_ITERATIONS);
  assert_true(it0 >= 1 && fwt_scalar(c, FW_SCALAR_FACTORIZATIONS) >= 1);
  assert_int_equal(fw_advance(c, 1e3), FW_OK);
  double it = fwt_scalar(c, FW_SCALAR_ITERATIONS), fa = fwt_scalar(c, FW_SCALAR_FACTORIZATIONS);
  assert_true(it - it0 >= fwt_scalar(c, FW_SCALAR_STEPS));
  assert_true(fa <= it);
  /* a trapezoid block far too long fails (it rings or Newton gives up):
   * the state unchanged, the work counted */
  fw_params *p = fwt_paper_params(FWT_Q_BAR_LO, 0, NODES, FW_SCHEME_TRAPEZOID);
  fw_case *t = fwt_case_of(p);
  assert_non_null(t);
  double before = fwt_scalar(t, FW_SCALAR_ITERATIONS);
  int st = fw_step_block(t, 1e6);
  assert_true(st == FW_ERR_STEP_REJECTED || st == FW_ERR_NO_CONVERGENCE);
  assert_true(fwt_scalar(t, FW_SCALAR_ITERATIONS) > before);
  assert_true(fwt_scalar(t, FW_SCALAR_N) == 0 && fwt_scalar(t, FW_SCALAR_STEPS) == 0);
  fw_case_destroy(t);
  fw_case_destroy(c);
}

/* Largest difference in the unknowns of Newton (nodal p, p at b, a; scaled
 * units, p and a about 1) of two states on the same node set. */
static double newton_distance(const fw_fields *f, const fw_fields *g) {
  assert_int_equal(f->m, g->m);
  double d = fmax(fabs(f->a - g->a), fabs(f->pb - g->pb));
  for (int i = 0; i < f->m; i++) d = fmax(d, fabs(f->p[i] - g->p[i]));
  return d;
}

/* The state fw_advance returns with is polished (driver.c): its block's
 * stage equation solved once more from it, to FW_POLISH_SHARE of rtol,
 * where the stepping stops Newton at FW_NEWTON_SHARE. The reference: the
 * same stage equation solved from it to FW_NEWTON_TOL (1e-12). At each
 * report N the returned state is within FW_POLISH_SHARE rtol of the
 * reference in p and a, the stepping's own state (swapped out, into the
 * trial fields) within FW_NEWTON_SHARE rtol, and the polish moved it
 * closer (measured at N = 100, 1e3, 3e3: 2.2e-9, 1.7e-8, 3.6e-13 against
 * 2.9e-8, 5.5e-8, 4.6e-11). */
static void test_polish(void **state) {
  (void)state;
  const double rtol = 1e-4;
  fw_case *c = make(1, rtol);
  fw_integ *ig = &c->integ;
  fw_fields ref;
  assert_int_equal(fw_fields_alloc(&ref, ig->M), FW_OK);
  double worst_polished = 0, worst_stepped = 0;
  for (int k = 0; k < N_REPORT; k++) {
    assert_int_equal(fw_advance(c, REPORT[k]), FW_OK);
    fw_fields_copy(&ref, ig->cur, ig->M);
    fw_solver_stats stats = {0};
    char msg[FW_MSG_LEN];
    assert_int_equal(fw_stage_solve(&c->disc, &ig->stage, &ref, ig->stage_dN,
                                    FW_NEWTON_TOL, &stats, msg),
                     FW_OK);
    double dp = newton_distance(ig->cur, &ref);
    double ds = newton_distance(ig->trial, &ref);
    print_message("N = %g: polished %.2e, stepped %.2e from the solution\n",
                  REPORT[k], dp, ds);
    assert_true(dp < ds);
    worst_polished = fmax(worst_polished, dp);
    worst_stepped = fmax(worst_stepped, ds);
  }
  assert_true(worst_polished <= FW_POLISH_SHARE * rtol);
  assert_true(worst_stepped <= FW_NEWTON_SHARE * rtol);
  fw_fields_free(&ref);
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_meets_tolerance),
      cmocka_unit_test(test_Kw_N_invariance),
      cmocka_unit_test(test_steady_state),
      cmocka_unit_test(test_infinity),
      cmocka_unit_test(test_bad_arguments),
      cmocka_unit_test(test_work_counters),
      cmocka_unit_test(test_polish),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
