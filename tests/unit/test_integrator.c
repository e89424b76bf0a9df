/* The integrator layer on model problems, through its own interface
 * (fw_integ.h): the schemes' table (scheme.c) and the step-size law
 * (control.c) on y' = -lambda y, y(0) = 1, whose solution exp(-lambda N) is
 * known, independently of the wear model.
 *   - every scheme's measured order with variable steps (BDF2 with step
 *     ratios != 1);
 *   - the error constants C of the schemes and Cp of the predictor the
 *     error estimate compares with, against the measured local errors;
 *   - stiff decay: BDF2 damps lambda dN >> 1, the trapezoid rule rings;
 *   - a small adaptive loop of the scheme, Milne's estimate and the control
 *     law: the global error follows the tolerance. */
#include <stdlib.h>
#include "fw_case.h"
#include "fw_test_util.h"

/* One step of y' = -lambda y from the history yp[0..] (most recent first:
 * y(N), y(N - h[0]), ...) with the scheme's weights:
 *   y_new = B + b0 dN f(y_new),  B = sum c_k y_k + br dN f(y(N)). */
static double step(const fw_step_coef *k, const double *yp, double dN,
                   double lambda) {
  double B = k->br * dN * (-lambda * yp[0]);
  for (int j = 0; j < k->n; j++) B += k->c[j] * yp[j];
  return B / (1.0 + k->b0 * dN * lambda);
}

/* Error at N = T of a run with steps alternating between h r and h / r
 * (r = 1: constant). */
static double run_error(int scheme, double lambda, double T, int nsteps,
                        double r) {
  const fw_scheme_type *sc = fw_scheme_get(scheme);
  double y[3] = {1, 0, 0}, hpast[2] = {0, 0}, N = 0;
  int nhist = 0;
  /* alternate h r, h / r with the mean step T / nsteps */
  double h = T / nsteps * 2.0 / (r + 1.0 / r);
  for (int s = 0; s < nsteps; s++) {
    double dN = s == nsteps - 1 ? T - N : (s % 2 ? h / r : h * r);
    fw_step_coef k;
    sc->coef(hpast, nhist, dN, &k);
    double yn = step(&k, y, dN, lambda);
    y[2] = y[1];
    y[1] = y[0];
    y[0] = yn;
    hpast[1] = hpast[0];
    hpast[0] = dN;
    if (nhist < 2) nhist++;
    N += dN;
  }
  return fabs(y[0] - exp(-lambda * T));
}

/* Order from halving: log2 of the error ratio. */
static double order(int scheme, double r) {
  double e1 = run_error(scheme, 1.0, 2.0, 200, r);
  double e2 = run_error(scheme, 1.0, 2.0, 400, r);
  return log2(e1 / e2);
}

static void test_orders(void **state) {
  (void)state;
  const int schemes[2] = {FW_SCHEME_TRAPEZOID, FW_SCHEME_BDF2};
  const double ratios[3] = {1.0, 1.5, 2.2};
  for (int s = 0; s < 2; s++)
    for (int j = 0; j < 3; j++) {
      double q = order(schemes[s], ratios[j]);
      print_message("%s, step ratio %.1f: order %.3f\n",
                    fw_scheme_get(schemes[s])->name, ratios[j], q);
      /* second order; the first (trapezoid) step of BDF2 and the last
       * step's ratio shift it by less than 0.05 at these sizes */
      assert_close(q, 2.0, 0.025, 0);
      assert_int_equal(fw_scheme_get(schemes[s])->order, 2);
    }
}

/* The local error of one step from exact history, y(N + h) - y_c, is
 * C h^3 y''' to leading order; y''' = -lambda^3 y for the model problem.
 * The predictor of the error estimate (the quadratic through y(N - h1),
 * y(N) with the slope y'(N)) errs by Cp h^3 y'''. */
static void test_error_constants(void **state) {
  (void)state;
  const double lambda = 1.0, N = 0.3;
  const double omegas[3] = {1.0, 0.5, 1.7};
  for (int s = 0; s < 2; s++) {
    const fw_scheme_type *sc = fw_scheme_get(s);
    for (int j = 0; j < 3; j++) {
      double h = 1e-3, h1 = h / omegas[j], hp[2] = {h1, h1};
      double y[3] = {exp(-lambda * N), exp(-lambda * (N - h1)),
                     exp(-lambda * (N - 2 * h1))};
      fw_step_coef k;
      sc->coef(hp, 2, h, &k);
      double exact = exp(-lambda * (N + h)), y3 = -lambda * lambda * lambda * y[0];
      double C = (exact - step(&k, y, h, lambda)) / (h * h * h * y3);
      /* the table's predictor, the quadratic through y(N - h1), y(N) with
       * the slope y'(N) */
      double yp = k.pr * h * (-lambda * y[0]);
      for (int i = 0; i < k.np; i++) yp += k.pw[i] * y[i];
      double Cp = (exact - yp) / (h * h * h * y3);
      print_message("%s, omega %.1f: C %.6f (table %.6f), Cp %.6f (table %.6f)\n",
                    sc->name, omegas[j], C, k.C, Cp, k.Cp);
      /* leading order: the next term is O(h) = 1e-3 relative */
      assert_close(C, k.C, 5e-3, 0);
      assert_close(Cp, k.Cp, 5e-3, 0);
    }
  }
}

/* lambda dN = 1e4: BDF2's amplification tends to 0 (L-stable), the
 * trapezoid rule's to -1 (it rings at |y| ~ 1, the reason fw_advance's
 * check rejects ringing blocks and the README recommends BDF2). */
static void test_stiff_decay(void **state) {
  (void)state;
  double eb = run_error(FW_SCHEME_BDF2, 1e4, 10.0, 10, 1.0);
  double et = run_error(FW_SCHEME_TRAPEZOID, 1e4, 10.0, 10, 1.0);
  print_message("lambda dN = 1e4, 10 steps: |y| BDF2 %.3g, trapezoid %.3g\n",
                eb, et);
  assert_true(eb < 1e-6);
  assert_true(et > 0.5);
}

/* An adaptive run on y' = -y to N = 10 as the driver does it: Milne's
 * estimate le = C / (Cp - C) (y_c - y_p) against rtol |y| + atol, the
 * control law on acceptance and rejection. Control of the error per step
 * makes the steps scale as rtol^(-1/(q+1)) and the global error, the sum
 * of the local errors of the last time constant, as rtol^(q/(q+1)) = rtol^(2/3)
 * (Hairer, Norsett and Wanner I, II.4): what the test measures. */
static double adaptive(int scheme, double rtol, int *steps) {
  const fw_scheme_type *sc = fw_scheme_get(scheme);
  const double lambda = 1.0, T = 10.0, atol = 1e-3 * rtol;
  double y[3] = {1, 0, 0}, hp[2] = {0, 0}, N = 0, h = rtol;
  int nhist = 0, fails = 0;
  *steps = 0;
  while (N < T) {
    double dN = fmin(h, T - N);
    if (hp[0] > 0) dN = fmin(dN, fw_control_max_growth(hp[0]));
    fw_step_coef k;
    sc->coef(hp, nhist, dN, &k);
    double yn = step(&k, y, dN, lambda), f = 1;
    double yp = k.pr * dN * (-lambda * y[0]);
    for (int i = 0; i < k.np; i++) yp += k.pw[i] * y[i];
    if (k.Cp != 0) f = fabs(k.C / (k.Cp - k.C));
    double err = f * fabs(yn - yp) / (rtol * fabs(yn) + atol);
    if (err <= 1.0) {
      y[2] = y[1];
      y[1] = y[0];
      y[0] = yn;
      hp[1] = hp[0];
      hp[0] = dN;
      if (nhist < 2) nhist++;
      N += dN;
      h = fw_control_accepted(dN, err, sc->order, fails);
      fails = 0;
      (*steps)++;
    } else {
      assert_false(fw_control_give_up(++fails, dN, N));
      h = fw_control_rejected(dN, err, sc->order, 0);
    }
  }
  return fabs(y[0] - exp(-lambda * T)) / exp(-lambda * T);
}

static void test_tolerance_proportionality(void **state) {
  (void)state;
  for (int s = 0; s < 2; s++) {
    double e_first = 0, e_last = 0;
    int prev_steps = 0;
    for (double rtol = 1e-2; rtol > 0.5e-6; rtol *= 0.1) {
      int steps;
      double e = adaptive(s, rtol, &steps);
      print_message("%s rtol %.0e: relative error %.3g (%.2f rtol), %d steps\n",
                    fw_scheme_get(s)->name, rtol, e, e / rtol, steps);
      if (rtol < 0.5e-2 && !e_first) e_first = e; /* from 1e-3 on */
      e_last = e;
      /* 10^(1/3) = 2.15x the steps per decade */
      if (prev_steps)
        assert_true(steps > 1.8 * prev_steps && steps < 2.5 * prev_steps);
      prev_steps = steps;
    }
    double slope = log10(e_first / e_last) / 3.0;
    print_message("%s: global error ~ rtol^%.3f (theory 2/3)\n",
                  fw_scheme_get(s)->name, slope);
    /* measured 0.626 (trapezoid), 0.649 (BDF2) over 1e-3 .. 1e-6 */
    assert_close(slope, 2.0 / 3.0, 0.1, 0);
  }
}

/* The control law's limits: growth at most 2x, none after a rejection, at
 * least 0.2x on an error rejection, 0.25x after a failed solve, the
 * error law exponent -1/(q + 1). */
static void test_control_law(void **state) {
  (void)state;
  assert_close(fw_control_accepted(10, 0, 2, 0), 20, 0, 0);
  assert_close(fw_control_accepted(10, 1e-6, 2, 1), 10, 0, 0);
  assert_close(fw_control_accepted(10, 1.0, 2, 0), 9, 1e-15, 0);
  assert_close(fw_control_accepted(10, 0.125, 2, 0), 18, 1e-15, 0);
  assert_close(fw_control_rejected(10, 8.0, 2, 0), 4.5, 1e-15, 0);
  assert_close(fw_control_rejected(10, 1e9, 2, 0), 2, 1e-15, 0);
  assert_close(fw_control_rejected(10, 0, 2, 1), 2.5, 0, 0);
  assert_close(fw_control_max_growth(10), 20, 0, 0);
  assert_false(fw_control_give_up(FW_CONTROL_MAX_FAILS, 1, 1));
  assert_true(fw_control_give_up(FW_CONTROL_MAX_FAILS + 1, 1, 1));
  assert_true(fw_control_give_up(1, 0.5e-12, 1));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_orders),
      cmocka_unit_test(test_error_constants),
      cmocka_unit_test(test_stiff_decay),
      cmocka_unit_test(test_tolerance_proportionality),
      cmocka_unit_test(test_control_law),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
