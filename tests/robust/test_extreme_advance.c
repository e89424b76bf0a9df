/* fw_advance on the extreme cases (label extreme): one row per case, run
 * with blocks under error control far past the running-in, checked against
 * the closed-form asymptote (a_inf, W_inf) to the mesh error measured at
 * n = 100 plus the tolerance, with every error estimate finite and >= 0
 * and the steps counted. GSL's aborting default error handler stays in
 * place. Measured on this machine (a / a_inf - 1, W / W_inf - 1): the
 * paper's case -1.9e-4, -6.0e-3 at n = 100, the same for every case that
 * only rescales N (gamma, K_w) or changes the third body; Q* / (mu P) =
 * 0.99: -8.6e-4, -7.3e-3; Hertz: -2.4e-4, -4.8e-3; Q* / (mu P) = 1e-3 (a
 * slip zone of 3.4e-4 a(0), at rtol = 1e-6): -4.3e-8, -1.9e-2. Bounds: 1.5x
 * those. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "fw_test_cases.h"
#include "fw_test_util.h"

#define NODES 100
#define MAX_KV 4

typedef struct { int used; fw_param key; double value; } kv;
#define KV(k, v) {1, k, v}

typedef struct {
  const char *what;
  kv over[MAX_KV]; /* on top of the paper's case (gamma 0, BDF2, n = 100) */
  double N;        /* fw_advance to N */
  double tol_a, tol_W; /* |a/a_inf - 1|, |W/W_inf - 1| */
} row;

static const row ROWS[] = {
    {"paper, N = 1e9", {{0}}, 1e9, 2.9e-4, 9e-3},
    {"gamma 0.9", {KV(FW_GAMMA, 0.9)}, 1e8, 2.9e-4, 9e-3},
    {"gamma 0.99", {KV(FW_GAMMA, 0.99)}, 1e9, 2.9e-4, 9e-3},
    {"kappa, k_t 1e3", {KV(FW_GAMMA, 0.5), KV(FW_KAPPA_BAR, 1e3),
                        KV(FW_KT_BAR, 1e3)}, 1e8, 2.9e-4, 9e-3},
    {"kappa, k_t 1e-3", {KV(FW_GAMMA, 0.5), KV(FW_KAPPA_BAR, 1e-3),
                         KV(FW_KT_BAR, 1e-3)}, 1e8, 2.9e-4, 9e-3},
    {"K_w x 1e3", {KV(FW_KW_BAR, 1e3 * FWT_KW_BAR)}, 1e6, 2.9e-4, 9e-3},
    {"K_w x 1e-3", {KV(FW_KW_BAR, 1e-3 * FWT_KW_BAR)}, 1e11, 2.9e-4, 9e-3},
    {"Q*/(mu P) = 0.99", {KV(FW_Q_BAR, 0.01 * FWT_P_BAR)}, 1e8, 1.3e-3, 1.1e-2},
    {"Hertz", {KV(FW_D_BAR, 0)}, 1e8, 3.6e-4, 7.2e-3},
    {"trapezoid", {KV(FW_SCHEME, FW_SCHEME_TRAPEZOID)}, 1e8, 2.9e-4, 9e-3},
    {"rtol 1e-2", {KV(FW_RTOL, 1e-2)}, 1e9, 2.9e-4, 9e-3},
    /* a thin slip zone at a tight tolerance: Newton at small blocks near
     * the kink of b (KINK_FLOOR, contact.c), 650 blocks */
    {"Q*/(mu P) = 1e-3, rtol 1e-6",
     {KV(FW_Q_BAR, (1 - 1e-3) * FWT_P_BAR), KV(FW_RTOL, 1e-6)}, 1e9, 6.4e-8,
     2.9e-2},
};
#define NROWS (sizeof ROWS / sizeof ROWS[0])

static fw_case *make(const kv *over) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, NODES, FW_SCHEME_BDF2);
  assert_non_null(p);
  for (int k = 0; k < MAX_KV && over[k].used; k++)
    assert_int_equal(fw_params_set(p, over[k].key, over[k].value), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

static void test_rows(void **state) {
  (void)state;
  const fw_scalar est[4] = {FW_SCALAR_A, FW_SCALAR_W, FW_SCALAR_W_REMOVED,
                            FW_SCALAR_P_MAX};
  for (size_t r = 0; r < NROWS; r++) {
    const row *w = &ROWS[r];
    fw_case *c = make(w->over);
    int st = fw_advance(c, w->N);
    if (st) fprintf(stderr, "%s: %s\n", w->what, fw_case_errmsg(c));
    assert_int_equal(st, FW_OK);
    assert_true(fwt_scalar(c, FW_SCALAR_N) == w->N);
    double ea = fwt_scalar(c, FW_SCALAR_A) / fwt_scalar(c, FW_SCALAR_A_INF) - 1;
    double eW = fwt_scalar(c, FW_SCALAR_W) / fwt_scalar(c, FW_SCALAR_W_INF) - 1;
    printf("%-18s a/a_inf - 1 = %9.2e, W/W_inf - 1 = %9.2e, %4g blocks "
           "(%g rejected)\n", w->what, ea, eW, fwt_scalar(c, FW_SCALAR_STEPS),
           fwt_scalar(c, FW_SCALAR_REJECTED));
    assert_true(fabs(ea) <= w->tol_a && fabs(eW) <= w->tol_W);
    for (int k = 0; k < 4; k++) {
      double e = NAN;
      assert_int_equal(fw_get_scalar_error(c, est[k], FW_ERROR_TIME, &e),
                       FW_OK);
      assert_true(isfinite(e) && e >= 0);
    }
    fw_case_destroy(c);
  }
}

/* Q* = 0 (no slip): exact, whatever N; the steady state is the start. */
static void test_no_slip(void **state) {
  (void)state;
  const kv over[MAX_KV] = {KV(FW_Q_BAR, FWT_P_BAR), KV(FW_MU, 0.5)};
  fw_case *c = make(over);
  double a0d = fwt_scalar(c, FW_SCALAR_A0_DISCRETE);
  assert_int_equal(fw_advance(c, 1e12), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N) == 1e12);
  assert_true(fwt_scalar(c, FW_SCALAR_A) == a0d && fwt_scalar(c, FW_SCALAR_W) == 0);
  assert_true(fwt_scalar(c, FW_SCALAR_STEPS) == 1);
  assert_int_equal(fw_advance_to_steady_state(c, 1e13), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N_STEADY) == 0);
  /* at N = infinity too: no shear, sigma_xx finite at a(0) = c* */
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_OK);
  double x = fwt_scalar(c, FW_SCALAR_A0), sx = NAN, e = NAN;
  assert_int_equal(fw_get_sigma_xx(c, 1, &x, &sx), FW_OK);
  assert_true(sx == 0);
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_A0_DISCRETE,
                                       FW_ERROR_MESH, &e), FW_OK);
  assert_true(e >= 0);
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_P_MAX, FW_ERROR_TIME, &e),
                   FW_ERR_DOMAIN); /* as fw_get_scalar: no maximum */
  fw_case_destroy(c);
  /* K_w = 0: nothing wears either, the steady state is N = 0 */
  const kv kw0[MAX_KV] = {KV(FW_KW_BAR, 0)};
  c = make(kw0);
  assert_int_equal(fw_advance_to_steady_state(c, 1e6), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N_STEADY) == 0);
  assert_true(fwt_scalar(c, FW_SCALAR_W) == 0);
  /* the exact error of the discrete a(0), whatever the kind, at any N */
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_A0_DISCRETE,
                                       FW_ERROR_TOTAL, &e), FW_OK);
  double a0 = fwt_scalar(c, FW_SCALAR_A0);
  assert_close(e, fabs(fwt_scalar(c, FW_SCALAR_A0_DISCRETE) - a0),
               1e-9, 1e-15 * a0); /* the same difference, scaled */
  /* N = infinity is the asymptote of a wearing contact, not this one's:
   * refused, the case as it was */
  double N = fwt_scalar(c, FW_SCALAR_N), a = fwt_scalar(c, FW_SCALAR_A);
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_ERR_DOMAIN);
  assert_non_null(strstr(fw_case_errmsg(c), "K_w = 0"));
  assert_true(fwt_scalar(c, FW_SCALAR_N) == N && fwt_scalar(c, FW_SCALAR_A) == a);
  assert_int_equal(fw_get_scalar_error(c, FW_SCALAR_A0_DISCRETE,
                                       FW_ERROR_MESH, &e), FW_OK);
  assert_true(e > 0);
  fw_case_destroy(c);
}

/* The last block ends on N_target exactly (N + (N_target - N) can miss it
 * by an ulp), so a second call to the same N is a no-op. */
static void test_ends_exactly(void **state) {
  (void)state;
  const kv none[MAX_KV] = {{0}};
  fw_case *c = make(none);
  assert_int_equal(fw_step_block(c, 10.588192781707361), FW_OK);
  const double T = 27.065427501833941;
  assert_int_equal(fw_advance(c, T), FW_OK);
  assert_true(fwt_scalar(c, FW_SCALAR_N) == T);
  assert_int_equal(fw_advance(c, T), FW_OK);
  fw_case_destroy(c);
}

/* A nearly flat steel pad (R = 50 mm, d = 2 mm, P = 600 N/m: a(0) - d =
 * 1.7e-3 a(0)) on the 1600 elements its mesh needs: the first block starts
 * where the initial contact ended (a(dN) - a(0) -> 0 with dN; measured
 * 9e-14 m at dN = 1e-3, 4e-11 of a) and the run goes on. The initial edge
 * element is half the mesh's last element, 5.6e-8 of a(0) here: with the
 * kernel's divided differences taken from tabled values (which lose
 * a(0)/h of their digits) Newton's N = 0 and first-step solutions
 * differed by 4.4e-7 of a, and fw_advance gave up at N = 0 with 31 blocks
 * rejected. */
static void test_first_block_continuous(void **state) {
  (void)state;
  fw_params *p = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_SI, &p), FW_OK);
  const fw_param k[] = {FW_E, FW_NU, FW_R, FW_D, FW_P, FW_Q_STAR, FW_MU,
                        FW_KW, FW_GAMMA, FW_NODES, FW_SCHEME};
  const double v[] = {210e9, 0.3, 0.05, 0.002, 600, 180, 0.5, 5.5e-13, 0,
                      1600, FW_SCHEME_BDF2};
  for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
    assert_int_equal(fw_params_set(p, k[i], v[i]), FW_OK);
  fw_case *c = NULL;
  assert_int_equal(fw_case_create(p, &c), FW_OK);
  double a0 = fwt_scalar(c, FW_SCALAR_A);
  assert_int_equal(fw_step_block(c, 1e-3), FW_OK);
  double jump = fabs(fwt_scalar(c, FW_SCALAR_A) - a0) / a0;
  print_message("first block dN = 1e-3: a moved %.2e of a(0)\n", jump);
  assert_true(jump <= 1e-9);
  assert_int_equal(fw_advance(c, 1e3), FW_OK);
  fw_case_destroy(c);
  fw_params_destroy(p);
}

/* Fine meshes of thin stick zones (Q* / (mu P) = 0.99 and 0.999999 at
 * n = 1600, elements of 3e-7 of a(0) at d and c*): the initial contact
 * and the first blocks converge. With the kernel's short elements summed
 * from tabled values down to 1e-6 of their distance, the initial contact
 * of 0.99 did not (40 Newton iterations). */
static void test_fine_thin_stick_zones(void **state) {
  (void)state;
  const double r[2] = {0.99, 0.999999};
  for (int k = 0; k < 2; k++) {
    fw_params *p =
        fwt_paper_params((1 - r[k]) * FWT_P_BAR, 0, 1600, FW_SCHEME_BDF2);
    assert_non_null(p);
    fw_case *c = NULL;
    int st = fw_case_create(p, &c);
    if (st) fprintf(stderr, "%g: %s\n", r[k], fw_params_errmsg(p));
    assert_int_equal(st, FW_OK);
    assert_int_equal(fw_advance(c, 10), FW_OK);
    fw_case_destroy(c);
    fw_params_destroy(p);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rows),
      cmocka_unit_test(test_no_slip),
      cmocka_unit_test(test_ends_exactly),
      cmocka_unit_test(test_first_block_continuous),
      cmocka_unit_test(test_fine_thin_stick_zones),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
