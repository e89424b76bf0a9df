/* Unit tests of newton_matrix.c: the contact Newton matrix factorised
 * through its stick block (a case-constant LU, Sherman-Morrison in ka, the
 * Schur complement on the slip zone, the edge and a).
 *
 * Independent reference: the same runs with the stick block not eliminated
 * (ns = 0: the Newton matrix is assembled whole and factorised by dgetrf
 * with partial pivoting over all of it). Both are Newton's method on the
 * same exact residual with the same Jacobian up to rounding, so they stop
 * at the same iterates up to rounding; where a stopping test or a refresh
 * decision falls the other way on a rounding difference, the solutions
 * differ by at most about one Newton tolerance of the stepping and the
 * step control continues from there. */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

/* A paper case (BDF2, rtol 1e-4, n = 200) advanced to each N of REPORT,
 * with the stick block eliminated or not; a and (1-gamma) W there. */
#define NREP 3
static const double REPORT[NREP] = {1e3, 1e4, 1e5};

typedef struct {
  double a[NREP], W[NREP];
  int stick, lu_s;
  double blocks;
} run_result;

static void run(double Q, double gamma, int eliminate, run_result *r) {
  fw_case *c = fwt_paper_case(Q, gamma, 200, FW_SCHEME_BDF2);
  assert_non_null(c);
  fw_work *wk = &c->disc.wk;
  r->stick = wk->ns;
  if (!eliminate) wk->ns = 0;
  for (int k = 0; k < NREP; k++) {
    assert_int_equal(fw_advance(c, REPORT[k]), FW_OK);
    assert_int_equal(fw_get_half_width(c, &r->a[k]), FW_OK);
    assert_int_equal(fw_get_removed_volume(c, &r->W[k]), FW_OK);
  }
  r->lu_s = wk->lu_s;
  fw_get_scalar(c, FW_SCALAR_STEPS, &r->blocks);
  if (eliminate) assert_int_equal(r->stick, c->disc.mesh.ic + 1);
  fw_case_destroy(c);
}

/* The eliminated and the whole Newton matrix give the same runs at
 * rtol = 1e-4, for the paper's two shears and gamma = 0, 0.5: a and W to
 * 2e-9 and 3e-9 relative (measured at most 1.6e-10 and 3.1e-10: Newton
 * stops at 1e-9 to 1e-10 of the stepping), the same number of blocks; the
 * eliminated run did eliminate the stick nodes. */
static void test_same_runs(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO}, gs[2] = {0.0, 0.5};
  for (int iq = 0; iq < 2; iq++)
    for (int ig = 0; ig < 2; ig++) {
      run_result el, whole;
      run(Qs[iq], gs[ig], 1, &el);
      run(Qs[iq], gs[ig], 0, &whole);
      assert_true(el.stick > 0 && el.lu_s == el.stick);
      assert_int_equal(whole.lu_s, 0);
      double ea = 0, eW = 0;
      for (int k = 0; k < NREP; k++) {
        ea = fmax(ea, fabs(el.a[k] / whole.a[k] - 1));
        eW = fmax(eW, fabs(el.W[k] / whole.W[k] - 1));
      }
      print_message("Q %.3g gamma %.1f: stick unknowns %d, blocks %.0f / "
                    "%.0f, a differs %.2e, W %.2e (relative)\n",
                    Qs[iq], gs[ig], el.stick, el.blocks, whole.blocks, ea, eW);
      assert_true(el.blocks == whole.blocks);
      assert_true(ea <= 2e-9);
      assert_true(eW <= 3e-9);
    }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_same_runs),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
