/* The wear step. Archard's law over a cycle gives (2.3), (6.3): the wear
 * grows at the rate dw/dN = 2 K_w |s| p. The paper integrates it with the
 * trapezoid rule and dN = 1,
 *   w(N + dN) = w(N) + dN K_w [|s(N + dN)| p(N + dN) + |s(N)| p(N)],
 * which rings (amplification -> -1) for blocks much longer than the decay
 * time of the fastest wear mode, and then produces negative slip-zone
 * pressures. The variable-step BDF2 formula is L-stable and also second
 * order (omega = dN / dN_prev):
 *   w(N + dN) = [(1 + omega)^2 w(N) - omega^2 w(N - dN_prev)] / (1 + 2 omega)
 *             + 2 K_w dN (1 + omega)/(1 + 2 omega) |s(N + dN)| p(N + dN).
 * Either is w = B + h |s| p with B, h known before the step; its first step
 * (no history) is a trapezoid step. With the third-body slip term
 * s = sigma + gamma k_t p w (6.4) the wear at a node solves, given p, sigma,
 *   w (1 - sg h gamma k_t p^2) = B + sg h p sigma,  sg = sign(s).
 * The pressure enters as it is: the model has no separation condition.
 * A step is accepted only if it converged and, for a block longer than the
 * paper's cycle, no node's wear decreased and no slip-zone pressure was
 * driven markedly negative (the signs of ringing); a single cycle is the
 * model's own evolution and is not second-guessed. The committed state is
 * touched only on acceptance. */
#include <math.h>
#include <string.h>
#include "fw_internal.h"

int fw_wear_point(double B, double h, double gkt, double p, double sig,
                  double *w, double *s, double *dw_dsig, double *dw_dp) {
  for (int sg = 1; sg >= -1; sg -= 2) {
    double D = 1.0 - sg * h * gkt * p * p;
    if (!(D > 0)) continue; /* no solution with this sign of s */
    double wv = (B + sg * h * p * sig) / D;
    double sv = sig + gkt * p * wv;
    if (sg == 1 ? sv >= 0 : sv <= 0) {
      *w = wv;
      *s = sv;
      *dw_dsig = sg * h * p / D;
      *dw_dp = sg * h * (sig + 2.0 * gkt * p * wv) / D;
      return 0;
    }
  }
  if (!(1.0 - h * gkt * p * p > 0)) return -1; /* neither sign of s works */
  /* sv changed sign between the branches only through rounding: s = 0 */
  *w = B;
  *s = 0;
  *dw_dsig = *dw_dp = 0;
  return 0;
}

/* B = c0 w(N) + c1 w(N - dN_prev) + hr |s(N)| p(N) at every fixed node for a
 * block dN, and h of the scheme. */
static double history(fw_case *c, double dN, int scheme) {
  const fw_state *cs = &c->st;
  fw_work *wk = &c->wk;
  double h;
  if (scheme == FW_SCHEME_BDF2 && cs->dN_last > 0) {
    double om = dN / cs->dN_last, den = 1.0 + 2.0 * om;
    wk->hc0 = (1 + om) * (1 + om) / den;
    wk->hc1 = -om * om / den;
    wk->hr = 0;
    h = 2.0 * c->Kw * dN * (1 + om) / den;
  } else {
    h = dN * c->Kw;
    wk->hc0 = 1;
    wk->hc1 = 0;
    wk->hr = h;
  }
  for (int k = 0; k <= c->mesh.M; k++)
    wk->bhist[k] = wk->hc0 * cs->w[k] + wk->hc1 * cs->w_prev[k] +
                   wk->hr * fabs(cs->s[k]) * cs->p[k];
  return h;
}

/* The fixed element [X_k, X_k+1] holding x (binary search). */
static int interval(const fw_mesh *mesh, double x) {
  int lo = 0, hi = mesh->M;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (mesh->X[mid] <= x) lo = mid; else hi = mid;
  }
  return lo;
}

static double lin(double x0, double v0, double x1, double v1, double x) {
  return v0 + (v1 - v0) * (x - x0) / (x1 - x0);
}

/* Linear interpolation on the fixed mesh with one extra node (xb, vb): the
 * moving node b of an earlier state carries its own value. */
static double with_node(const fw_mesh *mesh, const double *v, double xb,
                        double vb, double x) {
  int k = interval(mesh, x);
  const double *X = mesh->X;
  if (xb > X[k] && xb < X[k + 1])
    return x <= xb ? lin(X[k], v[k], xb, vb, x) : lin(xb, vb, X[k + 1], v[k + 1], x);
  return lin(X[k], v[k], X[k + 1], v[k + 1], x);
}

double fw_wear_history_at(const fw_case *c, double x) {
  const fw_state *cs = &c->st;
  const fw_work *wk = &c->wk;
  double bn = cs->a - c->edge, Bb = wk->hc0 * cs->wb + wk->hr * fabs(cs->sb) * cs->pb;
  if (wk->hc1 != 0)
    Bb += wk->hc1 * with_node(&c->mesh, cs->w_prev, cs->b_prev, cs->wb_prev, bn);
  return with_node(&c->mesh, wk->bhist, bn, Bb, x);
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

static int check(fw_case *c, const fw_state *tr, double dN) {
  const fw_state *cs = &c->st;
  const double *X = c->mesh.X;
  int M = c->mesh.M;
  double wmax = 0, pmax = 0, L = c->a0 * c->model.Lx;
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
      return fw_error(c->msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g rejected: the wear at x = %.6g would "
                      "exceed its asymptotic value by %.3g of the peak; use "
                      "a smaller dN",
                      dN, X[i] * L, over / winf_max);
  }
  for (int i = c->mesh.ic + 1; i <= M && X[i] < tr->a; i++) {
    if (tr->w[i] < cs->w[i] - REJECT_TOL * wmax)
      return fw_error(c->msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g rejected: wear would decrease at x = "
                      "%.6g (the time scheme rings); use a smaller dN",
                      dN, X[i] * L);
    /* a negative pressure that this step made more negative: the discrete
     * steady state itself may carry a small one (coarse meshes) */
    if (tr->p[i] < -REJECT_P_TOL * pmax &&
        tr->p[i] < cs->p[i] - REJECT_P_TOL * pmax)
      return fw_error(c->msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g rejected: slip-zone pressure %.3g of "
                      "the peak at x = %.6g; use a smaller dN",
                      dN, tr->p[i] / pmax, X[i] * L);
  }
  return FW_OK;
}

/* Newton's first guess for a block dN: the last two states extrapolated
 * linearly to N + dN (the committed state itself on a run's first step), as
 * implicit integrators predict; the pressure of the state before is known
 * at every fixed node inside its contact (finish() in contact.c), and the
 * moving node b is kept in the mesh and ahead of the last active node. */
static void predict(const fw_case *c, const fw_state *cs, fw_state *tr,
                    double dN) {
  const double *X = c->mesh.X;
  if (cs->nhist < 1) return;
  double r = dN / cs->dN_last, a = cs->a + r * (cs->a - cs->a_prev);
  if (!(a - c->edge > X[cs->m - 1]) || !(a < X[c->mesh.M])) return;
  tr->a = a;
  for (int i = 0; i < cs->m; i++)
    tr->p[i] = cs->p[i] + r * (cs->p[i] - cs->p_prev[i]);
  tr->pb = cs->pb + r * (cs->pb - cs->pb_prev);
}

int fw_wear_trial(fw_case *c, double dN, int scheme, double tol,
                  int extrapolate, double *err_norm) {
  fw_state *cs = &c->st, *tr = &c->trial;
  double h = history(c, dN, scheme);
  fw_state_copy(tr, cs, c->mesh.M);
  if (extrapolate) predict(c, cs, tr, dN);
  int status = fw_contact_solve(c, cs, tr, h, dN, tol, c->msg);
  if (!status && dN > 1) status = check(c, tr, dN);
  if (status) return status;
  tr->N = cs->N + dN;
  tr->dN_last = dN;
  tr->W = fw_wear_volume(c, tr->w, tr->a);
  *err_norm = fw_step_error_local(c, cs, tr, dN, scheme);
  return FW_OK;
}

void fw_wear_commit(fw_case *c) {
  fw_state *cs = &c->st, *tr = &c->trial;
  int M = c->mesh.M;
  size_t bytes = ((size_t)M + 1) * sizeof *tr->w;
  fw_step_error_carry(c, cs, tr, tr->dN_last);
  /* the history of the next step: the states before it */
  memcpy(tr->w_prev, cs->w, bytes);
  memcpy(tr->p_prev, cs->p, bytes);
  tr->pb_prev = cs->pb;
  tr->b_prev = cs->a - c->edge;
  tr->wb_prev = cs->wb;
  tr->a_prev2 = cs->a_prev;
  tr->a_prev = cs->a;
  tr->m_prev2 = cs->m_prev;
  tr->m_prev = cs->m;
  tr->dN_prev2 = cs->dN_last;
  tr->nhist = cs->nhist < 2 ? cs->nhist + 1 : 2;
  tr->steps = cs->steps + 1;
  fw_state tmp = *cs; /* commit by swapping the buffers */
  *cs = *tr;
  *tr = tmp;
  fw_steady_record(c);
}

int fw_wear_step(fw_case *c, double dN, int scheme) {
  double err;
  int status = fw_wear_trial(c, dN, scheme, FW_NEWTON_TOL, 0, &err);
  if (!status) fw_wear_commit(c);
  return status;
}

double fw_wear_volume(const fw_case *c, const double *v, double a) {
  const double *X = c->mesh.X;
  double W = 0;
  for (int k = c->mesh.ic; k < c->mesh.M && X[k] < a; k++) {
    double x1 = fmin(X[k + 1], a);
    double v1 = v[k] + (v[k + 1] - v[k]) * (x1 - X[k]) / (X[k + 1] - X[k]);
    W += 0.5 * (v[k] + v1) * (x1 - X[k]);
  }
  return W;
}
