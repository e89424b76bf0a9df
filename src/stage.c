/* The stage equation of a step in N (fw_disc.h): the history term of the
 * time scheme at the nodes, the cycle equations solved for the new state
 * (contact.c), and the acceptance check.
 *
 * A step is accepted only if it converged and, for a block longer than the
 * paper's cycle, no node's wear decreased and no slip-zone pressure was
 * driven markedly negative (the signs of ringing: the trapezoid rule's
 * amplification tends to -1 for blocks much longer than the decay time of
 * the fastest wear mode), and no wear passed its asymptote; a single cycle
 * is the model's own evolution and is not second-guessed. */
#include <math.h>
#include "fw_disc.h"

/* B at every fixed node, and at the committed state's moving node b (where
 * the earlier states' wear is interpolated with their own b). */
static void history_term(fw_disc *c, const fw_stage *stg) {
  fw_work *wk = &c->wk;
  const fw_fields *cs = stg->past[0];
  for (int k = 0; k <= c->mesh.M; k++) {
    double B = 0;
    for (int j = 0; j < stg->n; j++) B += stg->coef[j] * stg->past[j]->w[k];
    wk->bhist[k] = B + stg->hr * fabs(cs->s[k]) * cs->p[k];
  }
  wk->b_hist = fw_disc_b(c, cs->a);
  double Bb = stg->coef[0] * cs->wb + stg->hr * fabs(cs->sb) * cs->pb;
  for (int j = 1; j < stg->n; j++) {
    const fw_fields *f = stg->past[j];
    if (stg->coef[j] != 0)
      Bb += stg->coef[j] * fw_mesh_interp(&c->mesh, f->w, fw_disc_b(c, f->a),
                                          f->wb, wk->b_hist);
  }
  wk->Bb = Bb;
}

/* Relative size of a wear decrease or a negative slip-zone pressure that
 * marks a ringing (rejected) step; far above the rounding of the Newton
 * solution (1e-12) and far below any physical change of a step. */
#define REJECT_TOL 1e-4   /* wear decrease, of the maximum wear */
#define REJECT_P_TOL 1e-4 /* negative slip-zone pressure, of the peak */
/* Removed wear beyond the asymptotic profile (1 - gamma) w_inf(x) (5.7),
 * of its peak: the exact w(x, N) rises to w_inf(x) from below, the discrete
 * one too (see the tests); a block far too long for the wear beyond the
 * moving node b (passive nodes, not collocated) once committed W = 1e78
 * near steady state (dN = 1e100), or W within 1 % of W_inf but a state from
 * which no step converged (dN = 2e11). */
#define REJECT_W_TOL 5e-2

static int check(const fw_disc *c, const fw_fields *cs, const fw_fields *tr,
                 double dN, char *msg) {
  const double *X = c->mesh.X;
  int M = c->mesh.M;
  double wmax = 0, pmax = 0, L = c->Lx;
  for (int i = 0; i <= M; i++) {
    wmax = fmax(wmax, tr->w[i]);
    pmax = fmax(pmax, tr->p[i]);
  }
  double winf_max = 0;
  for (int i = c->mesh.ic + 1; i <= M; i++)
    winf_max = fmax(winf_max, c->winf[i]);
  for (int i = c->mesh.ic + 1; i <= M; i++) {
    double over = (1.0 - c->gamma) * tr->w[i] - c->winf[i];
    if (!(over <= REJECT_W_TOL * winf_max))
      return fw_error(msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g rejected: the wear at x = %.6g would "
                      "exceed its asymptotic value by %.3g of the peak; use "
                      "a smaller dN",
                      dN, X[i] * L, over / winf_max);
  }
  for (int i = c->mesh.ic + 1; i <= M && X[i] < tr->a; i++) {
    if (tr->w[i] < cs->w[i] - REJECT_TOL * wmax)
      return fw_error(msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g rejected: wear would decrease at x = "
                      "%.6g (the time scheme rings); use a smaller dN",
                      dN, X[i] * L);
    /* a negative pressure that this step made more negative: the discrete
     * steady state itself may carry a small one (coarse meshes) */
    if (tr->p[i] < -REJECT_P_TOL * pmax &&
        tr->p[i] < cs->p[i] - REJECT_P_TOL * pmax)
      return fw_error(msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g rejected: slip-zone pressure %.3g of "
                      "the peak at x = %.6g; use a smaller dN",
                      dN, tr->p[i] / pmax, X[i] * L);
  }
  return FW_OK;
}

int fw_stage_solve(fw_disc *c, const fw_stage *stg, fw_fields *tr, double dN,
                   double tol, fw_solver_stats *stats, char *msg) {
  const fw_fields *cs = stg->past[0];
  history_term(c, stg);
  int status = fw_contact_solve(c, cs, tr, stg->h, dN, tol, stats, msg);
  if (!status && dN > 1) status = check(c, cs, tr, dN, msg);
  if (status) return status;
  tr->N = cs->N + dN;
  tr->W = fw_fields_volume(c, tr->w, tr->a);
  return FW_OK;
}
