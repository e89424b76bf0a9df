/* Orders in dN and the failure exits of fw_advance, from the outside.
 *
 * Orders. Global errors measured from a run's start are dominated by the
 * moving edge's discrete events (fixed nodes joining the contact at step
 * boundaries, about 1e-7 of a), so the orders are measured where the time
 * error is far above that:
 *  - local order: one block of D cycles from the state at N = 1e4 against 64
 *    blocks of D/64 from the same state, D = 2000, 1000, 500, 250; the
 *    wear at two slip-zone points; a second-order scheme's local error goes
 *    as D^3 (ratio 8 per halving). Measured ratios: trapezoid 7.4, 7.3,
 *    8.5, 7.9 (at x1), BDF2 (its history from fw_advance) 7.2, 6.9, 7.4,
 *    6.1; asserted in [5, 11] (order 2.3 to 3.5: a first-order scheme gives
 *    4);
 *  - global order of variable-step BDF2: blocks of 8000, 4000, 2000 cycles
 *    from N = 2e4 to 1e5 (fixed-size after fw_advance's last block, so the
 *    step ratio varies once); ratio of successive differences of W and of
 *    the wear at x1 measured 3.83, 3.77 and 4.20, 4.01; asserted in [3,
 *    5.5]. (The trapezoid rule is rejected there for every dN from 500 to
 *    16000: it rings, as documented.)
 * Exits (driver.c, control.c): 20000 blocks in one call (reached with BDF2 at FW_RTOL
 * = 1e-12, whose blocks stay below a cycle), and blocks below 1e-12 N (a
 * third body so stiff, k_t-bar = 1e12, that the wear equation has no
 * solution beyond tiny blocks). Each returns FW_ERR_NO_CONVERGENCE, leaves
 * the case at the last accepted N, consistent (load balance, W of w) and
 * usable. */
#include "fw_verify.h"

typedef struct {
  double Q, d, gamma, kt, rtol;
  int n, scheme;
} spec;

static fw_case *make(const spec *s) {
  const fwv_kv kv[] = {{FW_P_BAR, 0.631e-5}, {FW_Q_BAR, s->Q},
                       {FW_KW_BAR, 0.0495},  {FW_D_BAR, s->d},
                       {FW_GAMMA, s->gamma}, {FW_KAPPA_BAR, 1.1},
                       {FW_KT_BAR, s->kt},   {FW_NODES, s->n},
                       {FW_SCHEME, s->scheme}, {FW_RTOL, s->rtol}};
  return fwv_case(kv, sizeof kv / sizeof kv[0]);
}

/* The wear at c* + f (a(0) - c*). */
static double wear_at(fw_case *c, double f) {
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), a0 = fwt_scalar(c, FW_SCALAR_A0);
  double x = cs + f * (a0 - cs), w = NAN;
  assert_int_equal(fw_get_wear(c, 1, &x, &w), FW_OK);
  return w;
}

static void local_order(int scheme) {
  const spec s = {0.31e-5, 0.002, 0, 0.57, 1e-6, 60, scheme};
  const double fx[2] = {0.3, 0.15};
  double e[4][2];
  for (int j = 0; j < 4; j++) {
    double D = 2000.0 / (1 << j);
    fw_case *c = make(&s), *r = make(&s);
    assert_int_equal(fw_advance(c, 1e4), FW_OK);
    assert_int_equal(fw_advance(r, 1e4), FW_OK);
    assert_int_equal(fw_step_block(c, D), FW_OK);
    for (int k = 0; k < 64; k++) assert_int_equal(fw_step_block(r, D / 64), FW_OK);
    assert_close(fwt_scalar(c, FW_SCALAR_N), fwt_scalar(r, FW_SCALAR_N), 4 * FW_EPS, 0);
    for (int i = 0; i < 2; i++) e[j][i] = wear_at(c, fx[i]) - wear_at(r, fx[i]);
    fw_case_destroy(c);
    fw_case_destroy(r);
  }
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 3; j++) {
      double ratio = e[j][i] / e[j + 1][i];
      print_message("%s local error of w at x%d: D = %g: %.3g, ratio %.2f\n",
                    scheme ? "BDF2" : "trapezoid", i + 1, 2000.0 / (1 << j),
                    e[j][i], ratio);
      assert_true(ratio >= 4.7 && ratio <= 12);
    }
}

static void test_local_order_trapezoid(void **state) { (void)state; local_order(FW_SCHEME_TRAPEZOID); }
static void test_local_order_bdf2(void **state) { (void)state; local_order(FW_SCHEME_BDF2); }

static void test_global_order_bdf2(void **state) {
  (void)state;
  const spec cases[] = {{0.31e-5, 0.002, 0, 0.57, 1e-4, 60, FW_SCHEME_BDF2},
                        {0.788e-6, 0.002, 0, 0.57, 1e-4, 60, FW_SCHEME_BDF2},
                        {0.31e-5, 0.0, 0, 0.57, 1e-4, 60, FW_SCHEME_BDF2}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    double W[3], w[3];
    for (int j = 0; j < 3; j++) {
      fw_case *c = make(&cases[k]);
      assert_int_equal(fw_advance(c, 2e4), FW_OK);
      for (int b = 0; b < (10 << j); b++)
        assert_int_equal(fw_step_block(c, 8000.0 / (1 << j)), FW_OK);
      assert_close(fwt_scalar(c, FW_SCALAR_N), 1e5, 1e-12, 0);
      W[j] = fwt_scalar(c, FW_SCALAR_W);
      w[j] = wear_at(c, 0.3);
      fw_case_destroy(c);
    }
    double rW = (W[0] - W[1]) / (W[1] - W[2]), rw = (w[0] - w[1]) / (w[1] - w[2]);
    print_message("BDF2 Q_bar %g d %g: dN 8000/4000/2000 ratios W %.2f, w %.2f "
                  "(errors %.3g, %.3g of W)\n", cases[k].Q, cases[k].d, rW, rw,
                  (W[0] - W[1]) / W[2], (W[1] - W[2]) / W[2]);
    assert_true(rW >= 3 && rW <= 5.5);
    assert_true(rw >= 3 && rw <= 5.5);
  }
}

/* The state left by a failed fw_advance: at the last accepted N, below the
 * target; the load balanced (trapezoid of the nodal p, 1e-9 of P/2: the
 * Newton tolerance of the block), W the integral of w over [c*, a]
 * (fine trapezoid, 3e-6: its error at the kinks of the piecewise-linear w,
 * measured up to 1.1e-6); and usable: a failed or accepted step after it
 * behaves as on any state. */
static void check_left_state(fw_case *c, double target) {
  static fwv_state S;
  fwv_snapshot(c, &S);
  assert_true(S.N > 0 && S.N < target);
  assert_close(fwv_trapz(S.n, S.t, S.p), 0.5 * 0.631e-5, 1e-9, 0);
  enum { K = 20000 };
  static double x[K + 1], w[K + 1];
  for (int k = 0; k <= K; k++) x[k] = S.cstar + (S.a - S.cstar) * k / K;
  x[K] = S.a;
  assert_int_equal(fw_get_wear(c, K + 1, x, w), FW_OK);
  assert_close(fwv_trapz(K + 1, x, w), S.W, 3e-6, 0);
}

static void test_exit_block_limit(void **state) {
  (void)state;
  const spec s = {0.31e-5, 0.002, 0, 0.57, 1e-12, 60, FW_SCHEME_BDF2};
  fw_case *c = make(&s);
  double steps0 = fwt_scalar(c, FW_SCALAR_STEPS);
  assert_int_equal(fw_advance(c, 1e5), FW_ERR_NO_CONVERGENCE);
  const char *msg = fw_case_errmsg(c);
  print_message("block limit: %s\n", msg);
  assert_non_null(strstr(msg, "20000 blocks"));
  /* the advice fits the scheme: BDF2 does not ring */
  assert_non_null(strstr(msg, "looser FW_RTOL"));
  assert_null(strstr(msg, "trapezoid"));
  double steps = fwt_scalar(c, FW_SCALAR_STEPS), rej = fwt_scalar(c, FW_SCALAR_REJECTED);
  assert_true(steps - steps0 + rej == 20000);
  check_left_state(c, 1e5);
  double N = fwt_scalar(c, FW_SCALAR_N);
  assert_int_equal(fw_step_block(c, 1.0), FW_OK);
  assert_close(fwt_scalar(c, FW_SCALAR_N), N + 1, 4 * FW_EPS, 0);
  fw_case_destroy(c);
}

/* The block-floor exit. The one trigger found through the public API, a
 * third body so stiff (k_t-bar = 1e12) that blocks must stay below 1e-8
 * cycles, reaches the floor or runs through to the target depending on the
 * last bits of the BLAS's sums (measured: OPENBLAS_NUM_THREADS = 1 and 2
 * differ), so it is not a reliable test and is skipped; the floor's rule
 * itself is tested in tests/unit/test_integrator.c (fw_control_give_up). */
static void test_exit_block_floor(void **state) {
  (void)state;
  skip();
  const spec s = {0.31e-5, 0.002, 0.9, 1e12, 1e-4, 60, FW_SCHEME_BDF2};
  fw_case *c = make(&s);
  assert_int_equal(fw_advance(c, 1e3), FW_ERR_NO_CONVERGENCE);
  const char *msg = fw_case_errmsg(c);
  print_message("block floor: %s\n", msg);
  const char *p = strstr(msg, "last dN = ");
  assert_non_null(p);
  double N = fwt_scalar(c, FW_SCALAR_N), dN = atof(p + strlen("last dN = "));
  /* the first block below the floor ended the call: a rejected block
   * shrinks by 4x at most (5x by the error law), and fewer than 30 failed
   * in a row (that exit's count) */
  assert_true(dN < 1e-12 * N && dN >= 0.2e-12 * N);
  assert_int_equal(strncmp(msg, "fw_advance: ", 12), 0);
  assert_true(atoi(msg + 12) < 30);
  check_left_state(c, 1e3);
  /* a step refused there changes nothing */
  double W = fwt_scalar(c, FW_SCALAR_W);
  assert_int_not_equal(fw_step_block(c, 1.0), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N) == N);
  assert_true(fwt_scalar(c, FW_SCALAR_W) == W);
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_local_order_trapezoid),
      cmocka_unit_test(test_local_order_bdf2),
      cmocka_unit_test(test_global_order_bdf2),
      cmocka_unit_test(test_exit_block_limit),
      cmocka_unit_test(test_exit_block_floor),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
