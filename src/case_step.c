/* The stepping API of a case (fretwear.h): single steps and runs through
 * the integrator (driver.c), the jump to the closed-form asymptote, and the
 * failure convention: a failed call leaves the case usable, at the N it
 * reports, with the reason in its message. */
#include <math.h>
#include "fw_case.h"

static int at_infinity(fw_case *c) {
  return fw_error(c->msg, FW_ERR_DOMAIN,
                  "the case is at N = infinity (the closed-form asymptote)");
}

/* A failed step's status, or a caller's profile function that failed
 * anywhere in it: that is the reason, whatever the solver made of the
 * zeros it got instead. */
static int outcome(fw_case *c, int st) {
  if (st) {
    int ps = c->disc.prof.ops->status(c->disc.prof.data, c->msg);
    return ps ? ps : st;
  }
  c->msg[0] = '\0';
  return FW_OK;
}

static int step(fw_case *c, double dN, int scheme) {
  if (!c) return FW_ERR_NULL;
  if (c->at_infinity) return at_infinity(c);
  double N = c->integ.cur->N;
  if (!(dN > 0) || !isfinite(N + dN))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "block dN = %g must be > 0 and N + dN = %g finite", dN,
                    N + dN);
  if (c->disc.no_slip) { /* nothing wears: only the cycles advance */
    fw_integ_idle(&c->integ, dN);
    return outcome(c, FW_OK);
  }
  return outcome(c, fw_integ_step(&c->integ, &c->disc, dN, scheme, c->msg));
}

int fw_step_block(fw_case *c, double dN) {
  return step(c, dN, c ? c->model.scheme : 0);
}

int fw_step_cycle(fw_case *c) { return step(c, 1.0, FW_SCHEME_TRAPEZOID); }

static int advance(fw_case *c, double N_target, int to_steady) {
  if (!c) return FW_ERR_NULL;
  if (c->at_infinity) return at_infinity(c);
  if (N_target == HUGE_VAL) {
    if (to_steady)
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "N_max must be finite");
    if (!c->disc.no_slip && !(c->disc.Kw > 0))
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "N = infinity with K_w = 0: nothing wears, so the "
                      "state at every N is the initial contact (advance to "
                      "a finite N); the asymptotic state (a_inf, W_inf) is "
                      "that of a wearing contact, K_w > 0");
    c->at_infinity = 1;
    c->msg[0] = '\0';
    return FW_OK;
  }
  int st = fw_integ_advance(&c->integ, &c->disc, N_target, to_steady, c->msg);
  if (!st) c->msg[0] = '\0';
  return st;
}

int fw_advance(fw_case *c, double N_target) { return advance(c, N_target, 0); }

int fw_advance_to_steady_state(fw_case *c, double N_max) {
  return advance(c, N_max, 1);
}
