/* Adaptive blocks of cycles: fw_advance and the steady state.
 *
 * The controller is the one of an ODE integrator (GSL odeiv2, SUNDIALS
 * CVODE): a block dN is tried (wear.c), its local error is estimated
 * (step_error.c) and normed against the tolerances (1 = at tolerance); an
 * accepted block is committed, a rejected one changes nothing and is retried
 * smaller. The error of a second-order scheme goes as dN^3, hence
 *   dN_new = dN min(2, max(0.2, 0.9 err^(-1/3))),
 * growth capped at 2x the last accepted block (variable-step BDF2 is
 * zero-stable for ratios below 1 + sqrt 2). A block that fails to converge or
 * rings is retried at a quarter of its size.
 *
 * First block: a fraction rtol of the wear time tau = (wear scale) / (wear
 * rate at N), the wear scale being the mean asymptotic wear W_inf / (a_inf -
 * c*); the first steps' estimates are of lower order (overestimates), so
 * the controller then grows the block from there.
 *
 * Newton starts from the last two states extrapolated to the block's end
 * and stops at a thousandth of rtol (as CVODE predicts, and ties its
 * nonlinear tolerance to the error test), not at the rounding floor.
 *
 * Steady state: the running-in has ended at N_s when a(N) and W(N) changed
 * by less than rtol of themselves (W: plus atol over the slip zone) from
 * N_s to N = 10 N_s or later. A log of (N, a, W) about ten per decade
 * (FW_STEADY_LOG entries, older ones pruned) finds the state at N / 10. */
#include <math.h>
#include "fw_internal.h"

#define GROW_MAX 2.0
#define SHRINK_MIN 0.2
#define SAFETY 0.9
#define FAIL_SHRINK 0.25
#define MAX_FAILS 30
#define DN_FLOOR 1e-12 /* blocks below this share of N: give up */
#define MAX_BLOCKS 20000 /* per call (BDF2 reaches DBL_MAX in about 1200) */
#define LOG_RATIO 1.2589254117941673 /* 10^0.1 */
/* Newton's tolerance over rtol: the iteration error (p, a ~ 1 in the scaled
 * units) a thousandth of what the block may commit */
#define NEWTON_SHARE 1e-3

void fw_steady_record(fw_case *c) {
  const fw_state *s = &c->st;
  double (*lg)[3] = c->steady_log;
  int k = -1; /* the latest entry at or before N / 10 */
  for (int j = 0; j < c->nlog; j++)
    if (lg[j][0] <= 0.1 * s->N) k = j;
  if (!c->steady_found && k >= 0 &&
      fabs(s->a - lg[k][1]) <= c->model.rtol * s->a &&
      fabs(s->W - lg[k][2]) <= fw_step_error_tol(c, s->W, s->a)) {
    c->steady_found = 1;
    c->N_steady = lg[k][0];
  }
  if (k > 0) { /* entries before k are never needed again (N only grows) */
    for (int j = k; j < c->nlog; j++)
      for (int q = 0; q < 3; q++) lg[j - k][q] = lg[j][q];
    c->nlog -= k;
  }
  if (c->nlog > 0 && s->N < LOG_RATIO * lg[c->nlog - 1][0]) return;
  if (c->nlog == FW_STEADY_LOG) { /* cannot happen with the pruning above */
    for (int j = 1; j < c->nlog; j++)
      for (int q = 0; q < 3; q++) lg[j - 1][q] = lg[j][q];
    c->nlog--;
  }
  lg[c->nlog][0] = s->N;
  lg[c->nlog][1] = s->a;
  lg[c->nlog][2] = s->W;
  c->nlog++;
}

static double first_block(const fw_case *c) {
  const fw_state *s = &c->st;
  double rmax = 0;
  for (int i = 0; i <= c->mesh.M; i++)
    rmax = fmax(rmax, 2.0 * c->Kw * fabs(s->s[i]) * s->p[i]);
  if (!(rmax > 0)) return HUGE_VAL; /* no wear: one block does it */
  double wscale = c->W_inf_removed / (1.0 - c->gamma) / (c->a_inf - c->cstar);
  return c->model.rtol * wscale / rmax;
}

static int advance(fw_case *c, double N_target, int to_steady) {
  if (c->at_infinity)
    return fw_error(c->msg, FW_ERR_DOMAIN,
                    "the case is at N = infinity (the closed-form asymptote)");
  if (!(N_target >= c->st.N))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "N_target = %.17g must be >= the current N = %.17g",
                    N_target, c->st.N);
  if (isinf(N_target)) {
    if (to_steady)
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                      "N_max must be finite");
    c->at_infinity = 1;
    c->msg[0] = '\0';
    return FW_OK;
  }
  if (fw_case_no_slip(c) || !(c->Kw > 0)) {
    /* nothing wears (no slip, or K_w = 0): the state is final, exactly */
    if (N_target > c->st.N) {
      fw_case_idle(c, N_target - c->st.N);
      c->st.N = N_target; /* N + (T - N) may miss T by an ulp */
    }
    if (!c->steady_found) {
      c->steady_found = 1;
      c->N_steady = 0;
    }
    c->msg[0] = '\0';
    return FW_OK;
  }
  double h = c->h_next > 0 ? c->h_next : first_block(c);
  double newton_tol = fmax(FW_NEWTON_TOL, NEWTON_SHARE * c->model.rtol);
  int fails = 0;
  for (long blocks = 0;
       c->st.N < N_target && !(to_steady && c->steady_found); blocks++) {
    if (blocks == MAX_BLOCKS)
      return fw_error(c->msg, FW_ERR_NO_CONVERGENCE,
                      "fw_advance: %d blocks did not reach N = %.6g (the "
                      "case is at N = %.6g, blocks of %.3g); the trapezoid "
                      "rule rings near the steady state: use FW_SCHEME_BDF2",
                      MAX_BLOCKS, N_target, c->st.N, c->st.dN_last);
    double left = N_target - c->st.N, dN = h;
    if (c->st.dN_last > 0) dN = fmin(dN, GROW_MAX * c->st.dN_last);
    int clipped = dN >= 0.5 * left; /* end on the target, without a sliver */
    if (clipped) dN = dN >= left ? left : 0.5 * left;
    double err = 0;
    int st = fw_wear_trial(c, dN, c->model.scheme, newton_tol, 1, &err);
    if (st == FW_OK && err <= 1.0) {
      fw_wear_commit(c);
      if (dN == left) c->st.N = N_target; /* N + (T - N) may miss T by an ulp */
      double grow = err > 0 ? SAFETY * pow(err, -1.0 / 3.0) : GROW_MAX;
      /* no growth right after a rejection (Hairer and Wanner) */
      if (!clipped) h = dN * fmin(fails ? 1.0 : GROW_MAX, grow);
      fails = 0;
      continue;
    }
    if (st && st != FW_ERR_STEP_REJECTED && st != FW_ERR_NO_CONVERGENCE &&
        st != FW_ERR_SINGULAR)
      return st;
    c->rejected++;
    if (++fails > MAX_FAILS || dN < DN_FLOOR * c->st.N)
      return fw_error(c->msg, FW_ERR_NO_CONVERGENCE,
                      "fw_advance: %d blocks in a row rejected at N = %.6g "
                      "(last dN = %.3g%s); the case is at N = %.6g",
                      fails, c->st.N, dN,
                      st ? ", did not converge" : ", error too large",
                      c->st.N);
    h = st ? FAIL_SHRINK * dN
           : dN * fmax(SHRINK_MIN, SAFETY * pow(err, -1.0 / 3.0));
  }
  c->h_next = h;
  if (to_steady && !c->steady_found)
    return fw_error(c->msg, FW_ERR_NO_CONVERGENCE,
                    "no steady state to rtol = %.3g by N_max = %.6g",
                    c->model.rtol, N_target);
  c->msg[0] = '\0';
  return FW_OK;
}

int fw_advance(fw_case *c, double N_target) {
  if (!c) return FW_ERR_NULL;
  return advance(c, N_target, 0);
}

int fw_advance_to_steady_state(fw_case *c, double N_max) {
  if (!c) return FW_ERR_NULL;
  return advance(c, N_max, 1);
}
