/* A failed step changes nothing (label extreme). Table-driven: each row
 * provokes a refused fw_step_block or fw_step_cycle in a different way and
 * checks, with GSL's aborting handler in place,
 *   - the status is the row's, with a message;
 *   - the whole public state (fw_test_snapshot.h: every scalar, the nodes,
 *     the five fields at every node and on a grid) is bit for bit as before;
 *   - a retry with the block halved until it is accepted succeeds, and the
 *     case is then bit for bit in the state of a twin that never saw the
 *     refusal and took the accepted block directly (so nothing hidden, such
 *     as BDF2's history or the last block size, was touched either).
 * Blocks far too large for the trapezoid rule are among the rows: they must
 * be rejected (never committed with negative slip-zone pressure or
 * decreasing wear). The refusals of bad arguments (dN <= 0, NaN, inf) are in
 * test_bad_input.c. */
#include <math.h>
#include <string.h>

#include "fw_test_util.h"
#include "fw_test_cases.h"
#include "fw_test_snapshot.h"

typedef struct {
  const char *what;
  double Q, gamma, kt, Kw;
  int nodes, scheme;
  double N0;     /* BDF2/trapezoid blocks max(1, 0.02 N) up to N0 first */
  int cycle;     /* the refused call is fw_step_cycle (dN = 1) */
  double dN;     /* ... or fw_step_block(dN) */
  int want;      /* its status */
  const char *says; /* a phrase of the message */
} row;

static const row ROWS[] = {
    /* the trapezoid rule, blocks far beyond the fastest wear time scale
     * during running-in: Newton fails */
    {"trapezoid, dN = 1e5 at N = 1e4", FWT_Q_BAR_HI, 0, FWT_KT_BAR,
     FWT_KW_BAR, 60, FW_SCHEME_TRAPEZOID, 1e4, 0, 1e5, FW_ERR_NO_CONVERGENCE,
     "retry with a smaller dN"},
    {"trapezoid, dN = 1e9 at N = 1e4", FWT_Q_BAR_HI, 0, FWT_KT_BAR,
     FWT_KW_BAR, 60, FW_SCHEME_TRAPEZOID, 1e4, 0, 1e9, FW_ERR_NO_CONVERGENCE,
     "retry with a smaller dN"},
    /* BDF2 after a history of blocks: the step would make the slip-zone
     * pressure negative; a refused block must not touch the history the
     * next block's formula uses */
    {"BDF2, dN = 1e5 at N = 1e5", FWT_Q_BAR_HI, 0, FWT_KT_BAR, FWT_KW_BAR,
     60, FW_SCHEME_BDF2, 1e5, 0, 1e5, FW_ERR_STEP_REJECTED,
     "slip-zone pressure"},
    {"BDF2, dN = 1e12 at N = 1e5", FWT_Q_BAR_HI, 0, FWT_KT_BAR, FWT_KW_BAR,
     60, FW_SCHEME_BDF2, 1e5, 0, 1e12, FW_ERR_STEP_REJECTED,
     "slip-zone pressure"},
    /* near steady state a huge block used to be accepted with the wear
     * next to c* blown up (W = 1e78 at dN = 1e100; 1.08 W_inf at dN =
     * 1e12, after which no step converged): now rejected, the wear may not
     * pass its asymptotic profile (5.7) */
    {"trapezoid, dN = 1e30 at N = 2e5", FWT_Q_BAR_HI, 0, FWT_KT_BAR,
     FWT_KW_BAR, 60, FW_SCHEME_TRAPEZOID, 2e5, 0, 1e30, FW_ERR_STEP_REJECTED,
     "exceed its asymptotic value"},
    {"BDF2, dN = 1e12 at N = 2e5", FWT_Q_BAR_HI, 0, FWT_KT_BAR, FWT_KW_BAR,
     60, FW_SCHEME_BDF2, 2e5, 0, 1e12, FW_ERR_STEP_REJECTED,
     "exceed its asymptotic value"},
    /* the third-body term: 1 - dN K_w gamma k_t p^2 <= 0 */
    {"gamma 0.9, k_t 1e3, dN = 1e9", FWT_Q_BAR_HI, 0.9, 1e3, FWT_KW_BAR, 60,
     FW_SCHEME_BDF2, 100, 0, 1e9, FW_ERR_STEP_REJECTED, "third-body"},
    /* a wear coefficient so large that one cycle is too long a step */
    {"Kw_bar = 1e6, one cycle", FWT_Q_BAR_HI, 0, FWT_KT_BAR, 1e6, 60,
     FW_SCHEME_TRAPEZOID, 0, 1, 1, FW_ERR_NO_CONVERGENCE,
     "retry with a smaller dN"},
};
#define NROWS (sizeof ROWS / sizeof ROWS[0])

static fw_case *make(const row *r) {
  fw_params *p = fwt_paper_params(r->Q, r->gamma, r->nodes, r->scheme);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_KW_BAR, r->Kw), FW_OK);
  assert_int_equal(fw_params_set(p, FW_KT_BAR, r->kt), FW_OK);
  assert_int_equal(fw_params_set(p, FW_MU, 0.5), FW_OK); /* sigma_xx too */
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  if (r->N0 > 0)
    assert_int_equal(fwt_run_blocks(c, r->N0, 0.02, 12, NULL, NULL, NULL),
                     FW_OK);
  return c;
}

/* The case steps on: a block from dN = 1 down, halved as the API advises
 * (a huge accepted block can leave a state from which dN = 1 does not
 * converge but a smaller block does: measured, trapezoid dN = 1.4e10 at
 * N = 2e5, then dN = 0.01). */
static void steps_on(fw_case *c) {
  int st = FW_OK, tries = 0;
  for (double dN = 1; (st = fw_step_block(c, dN)) != FW_OK && tries < 30;
       dN *= 0.5, tries++)
    assert_true(st == FW_ERR_STEP_REJECTED || st == FW_ERR_NO_CONVERGENCE);
  assert_int_equal(st, FW_OK);
}

static void test_failed_step_changes_nothing(void **state) {
  (void)state;
  static snapshot before, after, twin_snap;
  for (size_t k = 0; k < NROWS; k++) {
    const row *r = &ROWS[k];
    fw_case *c = make(r), *twin = make(r);
    snap(c, &before);
    int st = r->cycle ? fw_step_cycle(c) : fw_step_block(c, r->dN);
    print_message("%-34s status %d: %s\n", r->what, st, fw_case_errmsg(c));
    assert_int_equal(st, r->want);
    assert_non_null(strstr(fw_case_errmsg(c), r->says));
    snap(c, &after);
    same_bits(&before, &after);
    /* retry with halved blocks until one is accepted */
    double dN = r->dN;
    int tries = 0;
    do {
      dN *= 0.5;
      st = fw_step_block(c, dN);
      if (st != FW_OK) {
        assert_true(st == FW_ERR_STEP_REJECTED || st == FW_ERR_NO_CONVERGENCE);
        snap(c, &after);
        same_bits(&before, &after);
      }
    } while (st != FW_OK && ++tries < 200);
    assert_int_equal(st, FW_OK);
    assert_string_equal(fw_case_errmsg(c), "");
    print_message("%-34s accepted dN = %g after %d halvings\n", "", dN,
                  tries + 1);
    assert_int_equal(fw_step_block(twin, dN), FW_OK);
    snap(c, &after);
    snap(twin, &twin_snap);
    same_bits(&after, &twin_snap);
    /* and the step committed no negative slip-zone pressure beyond the
     * acceptance threshold, no decrease of W */
    double pmin, pmax;
    assert_int_equal(fw_get_scalar(c, FW_SCALAR_P_MIN_RAW, &pmin), FW_OK);
    assert_int_equal(fw_get_scalar(c, FW_SCALAR_P_MAX, &pmax), FW_OK);
    assert_true(pmin >= -1e-4 * pmax);
    assert_true(after.scalar[FW_SCALAR_W] >= before.scalar[FW_SCALAR_W]);
    steps_on(c);
    fw_case_destroy(c);
    fw_case_destroy(twin);
  }
}

/* Blocks far too large, both schemes, early in the running-in, in its
 * middle and near steady state: each is either refused and changes
 * nothing, or accepted with no slip-zone pressure below -1e-4 of the peak
 * and no wear decrease at any node beyond 1e-4 of the largest wear (the
 * acceptance rule of fretwear.h; W itself must not decrease), and the
 * removed volume no more than 1 % beyond its asymptotic value; the case
 * then still steps. */
static void test_huge_blocks_never_commit_ringing(void **state) {
  (void)state;
  static snapshot before, after;
  const double N0s[3] = {1e3, 1e4, 2e5}, dNs[5] = {1e4, 1e6, 1e9, 1e12, 1e300};
  int refused = 0, accepted = 0;
  for (int scheme = 0; scheme < 2; scheme++)
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 5; j++) {
        const row r = {"", FWT_Q_BAR_HI, 0, FWT_KT_BAR, FWT_KW_BAR, 60,
                       scheme, N0s[i], 0, dNs[j], 0, ""};
        fw_case *c = make(&r);
        snap(c, &before);
        int st = fw_step_block(c, dNs[j]);
        snap(c, &after);
        if (st) {
          assert_true(st == FW_ERR_STEP_REJECTED || st == FW_ERR_NO_CONVERGENCE);
          assert_true(strlen(fw_case_errmsg(c)) > 0);
          same_bits(&before, &after);
          refused++;
        } else {
          double pmin = after.scalar[FW_SCALAR_P_MIN_RAW];
          double pmax = after.scalar[FW_SCALAR_P_MAX], wmax = 0;
          assert_true(pmin >= -1e-4 * pmax);
          assert_true(after.scalar[FW_SCALAR_W] >= before.scalar[FW_SCALAR_W]);
          for (int k = 0; k < NX; k++) wmax = fmax(wmax, after.field[3][k]);
          for (int k = 0; k < NX; k++)
            assert_true(after.field[3][k] >= before.field[3][k] - 1e-4 * wmax);
          assert_true(after.scalar[FW_SCALAR_W_REMOVED] <=
                      1.01 * after.scalar[FW_SCALAR_W_REMOVED_INF]);
          steps_on(c);
          accepted++;
        }
        fw_case_destroy(c);
      }
  print_message("%d refused unchanged, %d accepted without ringing\n", refused,
                accepted);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_failed_step_changes_nothing),
      cmocka_unit_test(test_huge_blocks_never_commit_ringing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
