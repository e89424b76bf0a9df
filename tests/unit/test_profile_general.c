/* Unit tests of profile_general.c, the general-profile interface of a case:
 *   - closed-form cases never reach the general path (no profile object,
 *     the dispatch gives the closed form bit for bit);
 *   - the paper's flat punch with rounded edges given as a table with d on
 *     a knot (Steffen's spline is then the profile itself) and as a function
 *     reproduces the closed-form path's c*, a(0), the discrete a(0) and
 *     p(x, 0), p_inf, w_inf, a_inf and W_inf, and a whole wear evolution;
 *   - measured-style tables (uniform points): the Hertz cylinder exact, the
 *     flat punch with d not a knot and the power law A x^4 converging under
 *     a second-order envelope;
 *   - the refusals: a profile with d (or R in SI), a table that ends
 *     before the contact's reach, a failing profile function (at create
 *     and during a step, which leaves the case as it was);
 *   - SI: a table in metres gives the closed-form SI case.
 * Tolerances are stated at each test with their source. */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_cases.h"
#include "fw_test_util.h"

#define X_END 0.012 /* table end, x/R: a_inf = 0.0055 in the paper's cases */

static double punch(double x, double d) {
  return x > d ? 0.5 * (x - d) * (x - d) : 0.0;
}

/* The paper's parameters without d (a profile replaces it). */
static fw_params *paper_without_d(double Q, int nodes) {
  fw_params *prm = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_DIMENSIONLESS, &prm), FW_OK);
  assert_int_equal(fw_params_set(prm, FW_P_BAR, FWT_P_BAR) |
                       fw_params_set(prm, FW_Q_BAR, Q) |
                       fw_params_set(prm, FW_KW_BAR, FWT_KW_BAR) |
                       fw_params_set(prm, FW_GAMMA, 0.0) |
                       fw_params_set(prm, FW_NODES, nodes) |
                       fw_params_set(prm, FW_SCHEME, FW_SCHEME_BDF2),
                   FW_OK);
  return prm;
}

/* The flat punch (7.1) with d as a table of n uniform points on [0, X_END]. */
static fw_case *table_case(double Q, double d, int n, int nodes) {
  fw_params *prm = paper_without_d(Q, nodes);
  double *x = malloc(sizeof *x * n), *f = malloc(sizeof *f * n);
  for (int k = 0; k < n; k++) {
    x[k] = X_END * k / (n - 1);
    f[k] = punch(x[k], d);
  }
  assert_int_equal(fw_params_set_profile_table(prm, (size_t)n, x, f), FW_OK);
  free(x);
  free(f);
  fw_case *c = fwt_case_of(prm);
  assert_non_null(c);
  return c;
}

typedef struct { double d, offset; } punch_def;

static int punch_fn(double x, void *user, double *f, double *fp) {
  const punch_def *p = user;
  *f = punch(x, p->d) + p->offset; /* f(0) is subtracted */
  *fp = x > p->d ? x - p->d : 0.0;
  return 0;
}

static fw_case *function_case(double Q, punch_def *p, int nodes) {
  fw_params *prm = paper_without_d(Q, nodes);
  assert_int_equal(fw_params_set_profile_function(prm, punch_fn, p), FW_OK);
  fw_case *c = fwt_case_of(prm);
  assert_non_null(c);
  return c;
}

static fw_case *closed_case(double Q, double d, int nodes) {
  fw_params *prm = paper_without_d(Q, nodes);
  assert_int_equal(fw_params_set(prm, FW_D_BAR, d), FW_OK);
  fw_case *c = fwt_case_of(prm);
  assert_non_null(c);
  return c;
}

static void test_closed_form_never_general(void **state) {
  (void)state;
  fw_case *c = closed_case(FWT_Q_BAR_HI, FWT_D_BAR, 64);
  const fw_profile *pr = &c->disc.prof;
  /* so no quadrature routine can be reached */
  assert_null(pr->ops->definition(pr->data));
  for (int i = 0; i <= 50; i++) {
    double X = 0.03 * i;
    assert_true(pr->ops->f(pr->data, X) == fw_profile_f(X, pr->d));
  }
  fw_case_destroy(c);
  fw_case *g = table_case(FWT_Q_BAR_HI, FWT_D_BAR, 49, 64);
  const fw_gprofile *gp = g->disc.prof.ops->definition(g->disc.prof.data);
  assert_non_null(gp);
  assert_true(gp->evals > 0);
  fw_case_destroy(g);
}

/* General case g against closed case c: the scalars to rtol, the discrete
 * initial contact on the (same) nodes to ptol, the asymptotic fields. */
static void compare_cases(fw_case *g, fw_case *c, double rtol, double ptol) {
  const fw_scalar keys[5] = {FW_SCALAR_C_STAR, FW_SCALAR_A0, FW_SCALAR_A_INF,
                             FW_SCALAR_W_INF, FW_SCALAR_W_REMOVED_INF};
  for (int k = 0; k < 5; k++)
    assert_close(fwt_scalar(g, keys[k]), fwt_scalar(c, keys[k]), rtol, 0);
  assert_close(fwt_scalar(g, FW_SCALAR_A0_DISCRETE),
               fwt_scalar(c, FW_SCALAR_A0_DISCRETE), ptol, 0);
  double x[400], pg[400], pc[400];
  size_t n = 0, ng = 0;
  assert_int_equal(fw_get_nodes(c, 400, x, &n), FW_OK);
  assert_int_equal(fw_get_nodes(g, 0, NULL, &ng), FW_OK);
  assert_true(n == ng && n <= 400);
  assert_int_equal(fw_get_pressure(c, n, x, pc), FW_OK);
  assert_int_equal(fw_get_pressure(g, n, x, pg), FW_OK);
  for (size_t j = 0; j < n; j++) assert_close(pg[j], pc[j], 0, ptol * pc[0]);
  /* q* (3.6) on the (same) fixed nodes, scaled units: as the scalars */
  assert_int_equal(g->disc.mesh.M, c->disc.mesh.M);
  for (int i = 0; i < c->disc.mesh.ic; i++)
    assert_close(g->disc.qstar[i], c->disc.qstar[i], 0, rtol * c->disc.qstar[0]);
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), ai = fwt_scalar(c, FW_SCALAR_A_INF);
  double wmax = 0;
  for (int j = 0; j < 20; j++) {
    x[j] = cs * j / 20.0;           /* p_inf inside c* */
    x[20 + j] = cs + (ai - cs) * (j + 0.5) / 20.0; /* w_inf outside */
  }
  assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, 20, x, pc),
                   FW_OK);
  assert_int_equal(fw_get_asymptotic_field(g, FW_FIELD_PRESSURE, 20, x, pg),
                   FW_OK);
  for (int j = 0; j < 20; j++) assert_close(pg[j], pc[j], rtol, 0);
  assert_int_equal(
      fw_get_asymptotic_field(c, FW_FIELD_WEAR, 20, x + 20, pc), FW_OK);
  assert_int_equal(
      fw_get_asymptotic_field(g, FW_FIELD_WEAR, 20, x + 20, pg), FW_OK);
  for (int j = 0; j < 20; j++) wmax = fmax(wmax, pc[j]);
  for (int j = 0; j < 20; j++) assert_close(pg[j], pc[j], 0, rtol * wmax);
}

/* Exact data: the quadratures agree with the closed forms to rounding
 * (test_stick_general, test_asymptotic_general: below 1e-13): 1e-11 on the
 * scalars (measured below 1e-14); the function path carries cquad's 1e-11
 * target: 1e-10 (measured 3.1e-11, a(0)). The discrete contact solves,
 * started from guesses that differ at that level, both stop within Newton's
 * floor FW_NEWTON_FLOOR of the scaled p ~ 1 (contact.c): a(0) and p(x, 0)
 * to FW_NEWTON_FLOOR of the peak (measured within 2e-12). */
static void test_exact_table_and_function(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO};
  for (int i = 0; i < 2; i++) {
    fw_case *c = closed_case(Qs[i], FWT_D_BAR, 100);
    fw_case *g = table_case(Qs[i], FWT_D_BAR, 49, 100); /* d is knot 8 */
    compare_cases(g, c, 1e-11, FW_NEWTON_FLOOR);
    fw_case_destroy(g);
    punch_def p = {FWT_D_BAR, 0.0};
    g = function_case(Qs[i], &p, 100);
    compare_cases(g, c, 1e-10, FW_NEWTON_FLOOR);
    fw_case_destroy(g);
    fw_case_destroy(c);
  }
}

/* f(0) is subtracted: an offset of 100 times the profile's height at a(0)
 * changes the results by its rounding only, 100 eps relative in f (the
 * scalars: 1e-10 as for functions). */
static void test_function_offset(void **state) {
  (void)state;
  punch_def p0 = {FWT_D_BAR, 0.0}, p1 = {FWT_D_BAR, 4e-4};
  fw_case *c = function_case(FWT_Q_BAR_HI, &p0, 64);
  fw_case *g = function_case(FWT_Q_BAR_HI, &p1, 64);
  const fw_scalar keys[4] = {FW_SCALAR_C_STAR, FW_SCALAR_A0, FW_SCALAR_A_INF,
                             FW_SCALAR_W_REMOVED_INF};
  for (int k = 0; k < 4; k++)
    assert_close(fwt_scalar(g, keys[k]), fwt_scalar(c, keys[k]), 1e-10, 0);
  fw_case_destroy(g);
  fw_case_destroy(c);
}

/* The four scalars of a case: c*, a(0), a_inf, (1-gamma) W_inf. */
static const fw_scalar KEY4[4] = {FW_SCALAR_C_STAR, FW_SCALAR_A0,
                                  FW_SCALAR_A_INF, FW_SCALAR_W_REMOVED_INF};

/* The power-law punch f = A x^4 (A: a(0) about 0.005, as the paper's case). */
#define POW4_A 6731.0
static int pow4_fn(double x, void *user, double *f, double *fp) {
  (void)user;
  *f = POW4_A * x * x * x * x;
  *fp = 4 * POW4_A * x * x * x;
  return 0;
}

/* Relative errors of the four scalars of a table case of n uniform points
 * on [0, X_END] of (7.1) with d (pow4 = 0) or of A x^4, against ref. */
static void table_errors(double d, int pow4, int n, const double *ref,
                         double *err) {
  fw_params *prm = paper_without_d(FWT_Q_BAR_HI, 64);
  double *x = malloc(sizeof *x * n), *f = malloc(sizeof *f * n), fp;
  for (int k = 0; k < n; k++) {
    x[k] = X_END * k / (n - 1);
    if (pow4) pow4_fn(x[k], NULL, &f[k], &fp); else f[k] = punch(x[k], d);
  }
  assert_int_equal(fw_params_set_profile_table(prm, (size_t)n, x, f), FW_OK);
  free(x);
  free(f);
  fw_case *g = fwt_case_of(prm);
  assert_non_null(g);
  for (int k = 0; k < 4; k++) err[k] = fabs(fwt_scalar(g, KEY4[k]) / ref[k] - 1);
  fw_case_destroy(g);
}

static void reference(fw_case *c, double *ref) {
  for (int k = 0; k < 4; k++) ref[k] = fwt_scalar(c, KEY4[k]);
  fw_case_destroy(c);
}

/* Measured-style tables: n uniform points, h = X_END/(n - 1).
 * Hertz (d = 0): Steffen's spline of the even extension reproduces the
 * parabola, so the closed forms to rounding at every n: 64 eps on c*, a(0),
 * a_inf, and 1e-12 on W_inf, a difference of O(1) terms leaving 1e-2
 * (measured: 2 eps and 1.3e-14).
 * The flat punch with d inside an interval, and A x^4 against the function
 * path (cquad, 1e-11): Steffen's slopes are second-order accurate where its
 * limiter is idle, so f' errs by O(h^2), and the weights 1/sqrt(a^2 - t^2)
 * of (3.7) and (3.6) make the error depend on where a, c* and d fall
 * between knots: it oscillates in sign under an O(h^2) envelope. Asserted:
 * the error at n = 200 and 1000 is below the n = 50 error times
 * (h/h_50)^2, for each scalar (measured orders per pair: flat punch 2.8 to
 * 6.3, A x^4 1.5 to 3.5; margin at least 2.4). */
static void test_table_convergence(void **state) {
  (void)state;
  const int ns[3] = {50, 200, 1000};
  double ref[4], e[3][4];
  reference(closed_case(FWT_Q_BAR_HI, 0.0, 64), ref);
  for (int r = 0; r < 2; r++) {
    table_errors(0.0, 0, ns[r], ref, e[r]);
    for (int k = 0; k < 4; k++)
      assert_true(e[r][k] <= (k < 3 ? 64 * FW_EPS : 1e-12));
  }
  punch_def hertz = {0.0, 0.0}; /* and as a function: cquad's 1e-10 */
  fw_case *g = function_case(FWT_Q_BAR_HI, &hertz, 64);
  for (int k = 0; k < 4; k++)
    assert_close(fwt_scalar(g, KEY4[k]), ref[k], 1e-10, 0);
  fw_case_destroy(g);
  for (int pow4 = 0; pow4 < 2; pow4++) {
    if (!pow4) {
      reference(closed_case(FWT_Q_BAR_HI, FWT_D_BAR, 64), ref);
    } else {
      fw_params *prm = paper_without_d(FWT_Q_BAR_HI, 64);
      assert_int_equal(fw_params_set_profile_function(prm, pow4_fn, NULL),
                       FW_OK);
      reference(fwt_case_of(prm), ref);
    }
    for (int r = 0; r < 3; r++) table_errors(FWT_D_BAR, pow4, ns[r], ref, e[r]);
    for (int r = 1; r < 3; r++)
      for (int k = 0; k < 4; k++) {
        double h = (ns[0] - 1.0) / (ns[r] - 1.0);
        if (!(e[r][k] <= e[0][k] * h * h)) {
          print_error("%s, n = %d, scalar %d: error %.3g above %.3g\n",
                      pow4 ? "A x^4" : "flat punch", ns[r], k, e[r][k],
                      e[0][k] * h * h);
          fail();
        }
      }
  }
}

/* A whole wear evolution on the exact table against the closed-form path,
 * BDF2 blocks dN = 0.02 N to N = 1e5 (the running-in, past 99 % of the
 * change of a): the two runs solve the same equations from starts within
 * Newton's floor, and every step stops within it again: FW_NEWTON_FLOOR
 * relative on a(N), W(N) and p (of the peak). */
static void test_evolution_on_table(void **state) {
  (void)state;
  fw_case *c = closed_case(FWT_Q_BAR_HI, FWT_D_BAR, 64);
  fw_case *g = table_case(FWT_Q_BAR_HI, FWT_D_BAR, 49, 64);
  assert_int_equal(fwt_run_blocks(c, 1e5, 0.02, 20, NULL, NULL, NULL), FW_OK);
  assert_int_equal(fwt_run_blocks(g, 1e5, 0.02, 20, NULL, NULL, NULL), FW_OK);
  assert_close(fwt_scalar(g, FW_SCALAR_N), fwt_scalar(c, FW_SCALAR_N), 0, 0);
  assert_close(fwt_scalar(g, FW_SCALAR_A), fwt_scalar(c, FW_SCALAR_A),
               FW_NEWTON_FLOOR, 0);
  assert_close(fwt_scalar(g, FW_SCALAR_W), fwt_scalar(c, FW_SCALAR_W),
               FW_NEWTON_FLOOR, 0);
  double x[3] = {0.0, 0.003, 0.0045}, pg[3], pc[3];
  assert_int_equal(fw_get_pressure(c, 3, x, pc), FW_OK);
  assert_int_equal(fw_get_pressure(g, 3, x, pg), FW_OK);
  for (int j = 0; j < 3; j++)
    assert_close(pg[j], pc[j], 0, FW_NEWTON_FLOOR * pc[0]);
  fw_case_destroy(g);
  fw_case_destroy(c);
}

static void expect_refused(fw_params *prm, int status, const char *needle) {
  fw_case *c = NULL;
  int st = fw_case_create(prm, &c);
  if (st != status) print_error("status %d: %s\n", st, fw_params_errmsg(prm));
  assert_int_equal(st, status);
  assert_null(c);
  if (!strstr(fw_params_errmsg(prm), needle)) {
    print_error("message '%s' lacks '%s'\n", fw_params_errmsg(prm), needle);
    fail();
  }
}

typedef struct { long calls, fail_after; double d; } counted;

/* The flat punch, failing (code 5) once fail_after calls were made. */
static int counted_fn(double x, void *user, double *f, double *fp) {
  counted *k = user;
  if (++k->calls > k->fail_after) return 5;
  *f = punch(x, k->d);
  *fp = x > k->d ? x - k->d : 0.0;
  return 0;
}

static void test_refusals(void **state) {
  (void)state;
  double x[4] = {0, 0.001, 0.002, 0.004}, f[4] = {0, 0, 0.5e-6, 2e-6};
  fw_params *prm = paper_without_d(FWT_Q_BAR_HI, 64);
  assert_int_equal(fw_params_set_profile_table(prm, 4, x, f), FW_OK);
  /* the table ends before 1.05 a_inf */
  expect_refused(prm, FW_ERR_BAD_PARAM, "profile table ends at x = 0.004");
  assert_int_equal(fw_params_set(prm, FW_D_BAR, FWT_D_BAR), FW_OK);
  expect_refused(prm, FW_ERR_BAD_PARAM, "d_bar = 0.002");
  assert_int_equal(fw_params_clear_profile(prm), FW_OK);
  fw_case *c = NULL;
  assert_int_equal(fw_case_create(prm, &c), FW_OK); /* (7.1) again */
  fw_case_destroy(c);
  assert_int_equal(fw_params_set_profile_function(prm, NULL, NULL),
                   FW_ERR_NULL);
  fw_params_destroy(prm);

  /* a function failing at create, and one failing only in a step */
  counted k = {0, 10, FWT_D_BAR};
  prm = paper_without_d(FWT_Q_BAR_HI, 64);
  assert_int_equal(fw_params_set_profile_function(prm, counted_fn, &k), FW_OK);
  expect_refused(prm, FW_ERR_BAD_PARAM, "profile function returned 5 at x");
  k.calls = 0;
  k.fail_after = 1L << 60;
  assert_int_equal(fw_case_create(prm, &c), FW_OK);
  k.fail_after = k.calls; /* from now on */
  double a0 = fwt_scalar(c, FW_SCALAR_A), N0 = fwt_scalar(c, FW_SCALAR_N);
  assert_int_equal(fw_step_cycle(c), FW_ERR_BAD_PARAM);
  assert_non_null(strstr(fw_case_errmsg(c), "returned 5"));
  assert_true(fwt_scalar(c, FW_SCALAR_A) == a0 && fwt_scalar(c, FW_SCALAR_N) == N0);
  fw_case_destroy(c);
  fw_params_destroy(prm);

  /* SI: a profile replaces R */
  assert_int_equal(fw_params_create(FW_UNITS_SI, &prm), FW_OK);
  assert_int_equal(fw_params_set(prm, FW_E, 2e11) |
                       fw_params_set(prm, FW_NU, 0.3) |
                       fw_params_set(prm, FW_P, 1e4) |
                       fw_params_set(prm, FW_Q_STAR, 1e3) |
                       fw_params_set(prm, FW_MU, 0.5) |
                       fw_params_set(prm, FW_KW, 1e-15) |
                       fw_params_set(prm, FW_GAMMA, 0.0) |
                       fw_params_set(prm, FW_R, 0.01),
                   FW_OK);
  assert_int_equal(fw_params_set_profile_table(prm, 4, x, f), FW_OK);
  expect_refused(prm, FW_ERR_BAD_PARAM, "R = 0.01");
  fw_params_destroy(prm);
}

/* SI: the paper's punch at R = 10 mm as a table in metres (d a knot) gives
 * the closed-form SI case (same tolerance as the exact table above). */
static void test_si_table(void **state) {
  (void)state;
  const double E = 2.1e11, nu = 0.3, R = 0.01, d = FWT_D_BAR * R;
  const double mu = 0.5, P = 1e4, Qs = 0.5 * mu * P;
  fw_params *prm[2];
  for (int i = 0; i < 2; i++) {
    assert_int_equal(fw_params_create(FW_UNITS_SI, &prm[i]), FW_OK);
    assert_int_equal(fw_params_set(prm[i], FW_E, E) |
                         fw_params_set(prm[i], FW_NU, nu) |
                         fw_params_set(prm[i], FW_P, P) |
                         fw_params_set(prm[i], FW_Q_STAR, Qs) |
                         fw_params_set(prm[i], FW_MU, mu) |
                         fw_params_set(prm[i], FW_KW, 1e-15) |
                         fw_params_set(prm[i], FW_GAMMA, 0.0) |
                         fw_params_set(prm[i], FW_NODES, 64),
                     FW_OK);
  }
  assert_int_equal(fw_params_set(prm[0], FW_R, R) |
                       fw_params_set(prm[0], FW_D, d),
                   FW_OK);
  double x[97], f[97];
  for (int k = 0; k < 97; k++) { /* x/R on [0, 0.024], d = knot 8 */
    x[k] = R * 0.024 * k / 96;
    f[k] = R * punch(x[k] / R, FWT_D_BAR);
  }
  assert_int_equal(fw_params_set_profile_table(prm[1], 97, x, f), FW_OK);
  fw_case *c = fwt_case_of(prm[0]), *g = fwt_case_of(prm[1]);
  assert_non_null(c);
  assert_non_null(g);
  const fw_scalar keys[4] = {FW_SCALAR_C_STAR, FW_SCALAR_A0, FW_SCALAR_A_INF,
                             FW_SCALAR_W_REMOVED_INF};
  for (int k = 0; k < 4; k++)
    assert_close(fwt_scalar(g, keys[k]), fwt_scalar(c, keys[k]), 1e-11, 0);
  fw_case_destroy(g);
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_closed_form_never_general),
      cmocka_unit_test(test_exact_table_and_function),
      cmocka_unit_test(test_function_offset),
      cmocka_unit_test(test_table_convergence),
      cmocka_unit_test(test_evolution_on_table),
      cmocka_unit_test(test_refusals),
      cmocka_unit_test(test_si_table),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
