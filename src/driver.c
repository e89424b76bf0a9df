/* The driver of the stepping in N (fw_integ.h): one step (predict, stage
 * solve, local error, commit), and runs to a target N under local error
 * control (fw_advance), as an ODE integrator's evolve and driver (GSL
 * odeiv2, SUNDIALS CVODE): a block dN is tried, its local error estimated
 * (step_error.c) and normed against the tolerances (1 = at tolerance); an
 * accepted block is committed, a rejected one changes nothing and is
 * retried smaller (control.c).
 *
 * First block: a fraction rtol of the wear time tau = (wear scale) / (wear
 * rate at N), the wear scale being the mean asymptotic wear W_inf / (a_inf -
 * c*); the first steps' estimates are of lower order (overestimates), so
 * the controller then grows the block from there.
 *
 * Newton starts from the last two states extrapolated to the block's end
 * and stops at FW_NEWTON_SHARE of rtol (as CVODE predicts, and ties its
 * nonlinear tolerance to the error test), not at the rounding floor; the
 * state fw_advance returns with, the one a user reads, is then solved once
 * more from itself to FW_POLISH_SHARE of rtol (its block's stage equation),
 * as integrators keep the nonlinear tolerance of a step apart from the
 * accuracy of their output. */
#include <math.h>
#include "fw_integ.h"

/* Solve a step of dN into ig->trial and estimate its local error (*err: 1 =
 * at the tolerance) into ig->est_trial; the committed state is untouched.
 * The stage equation is kept in ig->stage (for polish). */
static int trial_step(fw_integ *ig, fw_disc *d, double dN, int scheme,
                      double tol, int predict, double *err, char *msg) {
  fw_step_coef k;
  fw_scheme_get(scheme)->coef(ig->hist.dN, ig->hist.n, dN, &k);
  fw_stage *stg = &ig->stage;
  stg->n = k.n;
  for (int j = 0; j < k.n; j++) {
    stg->coef[j] = k.c[j];
    stg->past[j] = j == 0 ? ig->cur : ig->hist.past[j - 1];
  }
  double rate_dN = 2.0 * d->Kw * dN; /* f = 2 K_w |s| p */
  stg->h = k.b0 * rate_dN;
  stg->hr = k.br * rate_dN;
  ig->stage_dN = dN;
  fw_fields_copy(ig->trial, ig->cur, ig->M);
  if (predict && ig->hist.n >= 1)
    fw_fields_predict(d, ig->cur, ig->hist.past[0], dN / ig->hist.dN[0],
                      ig->trial);
  int st = fw_stage_solve(d, stg, ig->trial, dN, tol, &ig->work.solver, msg);
  if (st) return st;
  *err = fw_step_error_local(ig, d, &k, ig->trial, dN, &ig->est_trial);
  return FW_OK;
}

/* Make the trial the committed state: its estimates carried forward, the
 * committed state into the history (pointers rotated), the observer told. */
static void commit(fw_integ *ig, const fw_disc *d, double dN) {
  fw_history *hs = &ig->hist;
  fw_step_error_carry(ig, ig->trial, dN, &ig->est_trial);
  fw_fields *oldest = hs->past[FW_HIST - 1];
  for (int k = FW_HIST - 1; k > 0; k--) {
    hs->past[k] = hs->past[k - 1];
    hs->dN[k] = hs->dN[k - 1];
  }
  hs->past[0] = ig->cur;
  hs->dN[0] = dN;
  if (hs->n < FW_HIST) hs->n++;
  ig->cur = ig->trial;
  ig->trial = oldest;
  fw_estimates e = ig->est; /* swapped: the nodal arrays change hands */
  ig->est = ig->est_trial;
  ig->est_trial = e;
  ig->work.steps++;
  const fw_fields *s = ig->cur;
  fw_steady_observe(&ig->steady, s->N, s->a, s->W, ig->rtol,
                    fw_step_error_tol(ig, d, s->W, s->a));
}

/* The committed state solved again from itself to tol, by the stage
 * equation of its block (ig->stage: the states it names are the history's,
 * untouched by the commit), and swapped in for it: the same N, the history
 * and the estimates as they were, its Newton iterations the block's and the
 * polish's. A polish that fails (it starts at a solution to a looser
 * tolerance) leaves the state as it was. */
static void polish(fw_integ *ig, fw_disc *d, double tol) {
  char msg[FW_MSG_LEN];
  fw_fields_copy(ig->trial, ig->cur, ig->M);
  if (fw_stage_solve(d, &ig->stage, ig->trial, ig->stage_dN, tol,
                     &ig->work.solver, msg))
    return;
  ig->trial->N = ig->cur->N;
  ig->trial->newton_iters += ig->cur->newton_iters;
  fw_fields *f = ig->cur;
  ig->cur = ig->trial;
  ig->trial = f;
}

int fw_integ_step(fw_integ *ig, fw_disc *d, double dN, int scheme,
                  char *msg) {
  double err;
  int st = trial_step(ig, d, dN, scheme, FW_NEWTON_TOL, 0, &err, msg);
  if (!st) commit(ig, d, dN);
  return st;
}

void fw_integ_idle(fw_integ *ig, double dN) {
  ig->cur->N += dN;
  ig->hist.dN[0] = dN;
  ig->work.steps++;
}

static double first_block(const fw_integ *ig, const fw_disc *d) {
  double rmax = 0;
  for (int i = 0; i <= d->mesh.M; i++)
    rmax = fmax(rmax, fw_fields_rate(d, ig->cur, i));
  if (!(rmax > 0)) return HUGE_VAL; /* no wear: one block does it */
  double wscale = d->W_inf_removed / (1.0 - d->gamma) / (d->a_inf - d->cstar);
  return ig->rtol * wscale / rmax;
}

static int advance(fw_integ *ig, fw_disc *d, double N_target, int to_steady,
                   double newton_tol, int *committed, char *msg) {
  fw_steady *sm = &ig->steady;
  if (isnan(N_target))
    return fw_error(msg, FW_ERR_BAD_ARGUMENT,
                    "N_target is NaN, not a number of cycles: give the N "
                    "to advance to (>= the current N = %.17g)", ig->cur->N);
  if (!(N_target >= ig->cur->N))
    return fw_error(msg, FW_ERR_BAD_ARGUMENT,
                    "N_target = %.17g must be >= the current N = %.17g",
                    N_target, ig->cur->N);
  if (d->no_slip || !(d->Kw > 0)) {
    /* nothing wears (no slip, or K_w = 0): the state is final, exactly */
    if (N_target > ig->cur->N) {
      fw_integ_idle(ig, N_target - ig->cur->N);
      ig->cur->N = N_target; /* N + (T - N) may miss T by an ulp */
    }
    if (!sm->found) {
      sm->found = 1;
      sm->N_steady = 0;
    }
    return FW_OK;
  }
  int order = fw_scheme_get(ig->scheme)->order;
  double h = ig->h_next > 0 ? ig->h_next : first_block(ig, d);
  int fails = 0;
  for (long blocks = 0; ig->cur->N < N_target && !(to_steady && sm->found);
       blocks++) {
    if (blocks == FW_CONTROL_MAX_BLOCKS)
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "fw_advance: %d blocks did not reach N = %.6g (the "
                      "case is at N = %.6g, blocks of %.3g)%s",
                      FW_CONTROL_MAX_BLOCKS, N_target, ig->cur->N,
                      ig->hist.dN[0],
                      ig->scheme == FW_SCHEME_BDF2
                          ? ": a looser FW_RTOL takes fewer blocks; call "
                            "fw_advance again to go on"
                          : "; the trapezoid rule rings near the steady "
                            "state: use FW_SCHEME_BDF2");
    double left = N_target - ig->cur->N, dN = h;
    if (ig->hist.dN[0] > 0) dN = fmin(dN, fw_control_max_growth(ig->hist.dN[0]));
    int clipped = dN >= 0.5 * left; /* end on the target, without a sliver */
    if (clipped) dN = dN >= left ? left : 0.5 * left;
    double err = 0;
    int st = trial_step(ig, d, dN, ig->scheme, newton_tol, 1, &err, msg);
    if (st == FW_OK && err <= 1.0) {
      commit(ig, d, dN);
      *committed = 1;
      if (dN == left) ig->cur->N = N_target; /* N + (T - N) may miss T */
      if (!clipped) h = fw_control_accepted(dN, err, order, fails);
      fails = 0;
      continue;
    }
    *committed = 0;
    if (st && st != FW_ERR_STEP_REJECTED && st != FW_ERR_NO_CONVERGENCE &&
        st != FW_ERR_SINGULAR)
      return st;
    ig->work.rejected++;
    if (fw_control_give_up(++fails, dN, ig->cur->N)) {
      const char *why = st ? ", did not converge" : ", error too large";
      if (fails > FW_CONTROL_MAX_FAILS)
        return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                        "fw_advance: %d blocks in a row rejected at N = %.6g "
                        "(last dN = %.3g%s); the case is at N = %.6g",
                        fails, ig->cur->N, dN, why, ig->cur->N);
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "fw_advance: blocks shrank below %g of N at N = %.6g "
                      "(%d rejected in a row, last dN = %.3g%s); the case "
                      "is at N = %.6g",
                      FW_CONTROL_DN_FLOOR, ig->cur->N, fails, dN, why,
                      ig->cur->N);
    }
    h = fw_control_rejected(dN, err, order, st != FW_OK);
  }
  ig->h_next = h;
  if (to_steady && !sm->found)
    return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                    "no steady state to rtol = %.3g by N_max = %.6g",
                    ig->rtol, N_target);
  return FW_OK;
}

int fw_integ_advance(fw_integ *ig, fw_disc *d, double N_target,
                     int to_steady, char *msg) {
  double newton_tol = fmax(FW_NEWTON_TOL, FW_NEWTON_SHARE * ig->rtol);
  double polish_tol = fmax(FW_NEWTON_TOL, FW_POLISH_SHARE * ig->rtol);
  int committed = 0; /* the last step tried is the committed state */
  int st = advance(ig, d, N_target, to_steady, newton_tol, &committed, msg);
  if (committed && polish_tol < newton_tol) polish(ig, d, polish_tol);
  return st;
}
