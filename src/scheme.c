/* The time schemes of the wear (2.3), dw/dN = f = 2 K_w |s| p, one table
 * entry each (fw_integ.h): the weights of a step, those of the explicit
 * predictor the error estimate compares it with (step_error.c), and the
 * local error constants of both.
 *
 * Trapezoid rule, the paper's (6.3) with dN for 1:
 *   w(N + dN) = w(N) + dN [f(N) + f(N + dN)] / 2,     C = -1/12;
 * it rings (amplification -> -1) for blocks much longer than the decay
 * time of the fastest wear mode.
 * Variable-step BDF2, L-stable and also second order (om = dN / dN_prev):
 *   w(N + dN) = [(1 + om)^2 w(N) - om^2 w(N - dN_prev)] / (1 + 2 om)
 *             + dN (1 + om) / (1 + 2 om) f(N + dN),
 *   C = -(1 + om)^2 / (6 om (1 + 2 om))  (-2/9 at om = 1);
 * its first step (no history) is a trapezoid step.
 * Predictor: the quadratic through w(N - dN_prev), w(N) with the slope
 * f(N) (Hermite), y(N + dN) - y_p = Cp dN^3 y''', Cp = (1 + dN_prev/dN)/6;
 * on the first step w(N) + dN f(N), of first order (Cp = 0 here). */
#include "fw_integ.h"

static void predictor(const double *hpast, int nhist, double dN,
                      fw_step_coef *k) {
  if (nhist < 1) { /* w(N) + dN f(N) */
    k->np = 1;
    k->pw[0] = 1;
    k->pr = 1;
    k->Cp = 0;
    return;
  }
  /* w(N) + dN f(N) + (w(N - h1) - w(N) + h1 f(N)) (dN / h1)^2 */
  double r = dN / hpast[0];
  k->np = 2;
  k->pw[0] = 1 - r * r;
  k->pw[1] = r * r;
  k->pr = 1 + r;
  k->Cp = (1 + hpast[0] / dN) / 6.0;
}

static void trapezoid(const double *hpast, int nhist, double dN,
                      fw_step_coef *k) {
  k->n = 1;
  k->c[0] = 1;
  k->br = k->b0 = 0.5;
  k->C = -1.0 / 12.0;
  predictor(hpast, nhist, dN, k);
}

static void bdf2(const double *hpast, int nhist, double dN, fw_step_coef *k) {
  if (nhist < 1 || !(hpast[0] > 0)) {
    trapezoid(hpast, nhist, dN, k);
    return;
  }
  double om = dN / hpast[0], den = 1.0 + 2.0 * om;
  k->n = 2;
  k->c[0] = (1 + om) * (1 + om) / den;
  k->c[1] = -om * om / den;
  k->br = 0;
  k->b0 = (1 + om) / den;
  k->C = -(1 + om) * (1 + om) / (6.0 * om * (1 + 2 * om));
  predictor(hpast, nhist, dN, k);
}

static const fw_scheme_type schemes[] = {
    {"trapezoid", 2, trapezoid}, /* FW_SCHEME_TRAPEZOID */
    {"bdf2", 2, bdf2},           /* FW_SCHEME_BDF2 */
};

const fw_scheme_type *fw_scheme_get(int scheme) {
  return &schemes[scheme == FW_SCHEME_BDF2 ? 1 : 0];
}
