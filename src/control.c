/* The step-size law of fw_advance (GSL odeiv2's control, CVODE's): the
 * local error of a scheme of order q goes as dN^(q+1), hence after a block
 * with error norm err (1 = at the tolerance)
 *   dN_new = dN min(GROW_MAX, max(SHRINK_MIN, SAFETY err^(-1/(q+1)))),
 * no growth right after a rejection (Hairer and Wanner), growth capped at
 * GROW_MAX times the last accepted block (variable-step BDF2 is zero-stable
 * for ratios below 1 + sqrt 2). A block whose solve failed (no convergence,
 * ringing) is retried at FAIL_SHRINK of its size. */
#include <math.h>
#include "fw_integ.h"

#define GROW_MAX 2.0
#define SHRINK_MIN 0.2
#define SAFETY 0.9
#define FAIL_SHRINK 0.25

static double law(double err, int order) {
  return SAFETY * pow(err, -1.0 / (order + 1));
}

double fw_control_accepted(double dN, double err, int order, int after_fail) {
  double grow = err > 0 ? law(err, order) : GROW_MAX;
  return dN * fmin(after_fail ? 1.0 : GROW_MAX, grow);
}

double fw_control_rejected(double dN, double err, int order,
                           int solve_failed) {
  if (solve_failed) return FAIL_SHRINK * dN;
  return dN * fmax(SHRINK_MIN, law(err, order));
}

double fw_control_max_growth(double dN_last) { return GROW_MAX * dN_last; }

int fw_control_give_up(int fails, double dN, double N) {
  return fails > FW_CONTROL_MAX_FAILS || dN < FW_CONTROL_DN_FLOOR * N;
}
