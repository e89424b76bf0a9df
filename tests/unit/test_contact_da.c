/* Unit tests of contact_da.c: the Newton matrix's column in a, dR/da of the
 * cycle equations at fixed pressures.
 *
 * Independent reference: central difference quotients of the residual
 * itself (fw_contact_residual at a -+ delta, the node set kept), with
 * delta = 1e-5 a and half that, at states of the paper's two shears with
 * gamma = 0 and 0.5 on n = 200: the initial contact (no wear, no history)
 * and the ends of fw_advance to N = 1e3 and 1e5 (the stage of the last
 * block: wear, slip and the history at b all moving with a). At N = 0 and
 * 1e3 the quotients' error is their truncation: it falls by 4 when delta
 * halves (measured 0.245 to 0.271), and their Richardson extrapolation
 * meets the column to 1.3e-7 of its largest entry (the quotients
 * themselves 7e-5 and 2e-5). Near the steady state (N = 1e5) the
 * residual's rounding leads (the quotients do not converge; they meet the
 * column to 3.6e-6). A term wrong shows far above the tolerances: b's rate
 * beta 1 % off moves the column by 5e-3 of its largest entry at N = 0, the
 * history's slope at b left out by 0.36 at N = 1e3 (measured). */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define DELTA 1e-5 /* of a: the quotients' steps DELTA and DELTA / 2 */
#define TOL_EXTRAPOLATED 5e-7 /* measured 1.3e-7 */
#define TOL_ROUNDING 1e-5     /* measured 3.6e-6 */

/* The column at the state the case holds, and the central quotients of the
 * residual with steps delta and delta / 2; the differences to the column,
 * relative to its largest entry: e[0], e[1] of the quotients, e[2] of
 * their Richardson extrapolation (4 D(delta/2) - D(delta)) / 3. */
static void column_errors(fw_case *c, double h, double e[3]) {
  fw_disc *d = &c->disc;
  fw_work *wk = &d->wk;
  const fw_fields *cur = c->integ.cur;
  fw_fields tr = *cur;
  int n1 = cur->m + 2;
  double *r = malloc(4 * (size_t)n1 * sizeof *r);
  double *col = malloc((size_t)n1 * sizeof *col);
  assert_non_null(r);
  assert_non_null(col);
  memcpy(wk->pc, cur->p, (size_t)cur->m * sizeof *wk->pc);
  wk->pc[cur->m] = cur->pb;
  assert_int_equal(fw_contact_residual(d, &tr, h, r), 0);
  fw_contact_da(d, &tr, col);
  double da[2] = {DELTA * cur->a, 0.5 * DELTA * cur->a};
  for (int k = 0; k < 4; k++) {
    tr.a = cur->a + (k % 2 ? -1 : 1) * da[k / 2];
    assert_int_equal(fw_contact_residual(d, &tr, h, r + k * n1), 0);
  }
  double big = 0;
  e[0] = e[1] = e[2] = 0;
  for (int i = 0; i < n1; i++) {
    double D0 = (r[i] - r[n1 + i]) / (2 * da[0]);
    double D1 = (r[2 * n1 + i] - r[3 * n1 + i]) / (2 * da[1]);
    big = fmax(big, fabs(col[i]));
    e[0] = fmax(e[0], fabs(col[i] - D0));
    e[1] = fmax(e[1], fabs(col[i] - D1));
    e[2] = fmax(e[2], fabs(col[i] - (4 * D1 - D0) / 3));
  }
  for (int k = 0; k < 3; k++) e[k] /= big;
  free(r);
  free(col);
}

static void test_against_quotient(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO}, gs[2] = {0.0, 0.5};
  const double Ns[3] = {0, 1e3, 1e5};
  for (int iq = 0; iq < 2; iq++)
    for (int ig = 0; ig < 2; ig++) {
      fw_case *c = fwt_paper_case(Qs[iq], gs[ig], 200, FW_SCHEME_BDF2);
      assert_non_null(c);
      for (int k = 0; k < 3; k++) {
        if (Ns[k] > 0) assert_int_equal(fw_advance(c, Ns[k]), FW_OK);
        double e[3];
        column_errors(c, Ns[k] > 0 ? c->integ.stage.h : 0.0, e);
        print_message("Q %.3g gamma %.1f N %.0e: quotients %.2e, %.2e "
                      "(ratio %.3f), extrapolated %.2e\n",
                      Qs[iq], gs[ig], Ns[k], e[0], e[1], e[1] / e[0], e[2]);
        if (Ns[k] <= 1e3) { /* the quotients' truncation leads */
          assert_true(e[1] / e[0] >= 0.2 && e[1] / e[0] <= 0.3);
          assert_true(e[2] <= TOL_EXTRAPOLATED);
        } else { /* their rounding leads */
          assert_true(e[0] <= TOL_ROUNDING && e[1] <= TOL_ROUNDING);
        }
      }
      fw_case_destroy(c);
    }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_against_quotient),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
