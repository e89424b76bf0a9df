/* The local error of a step in N by Milne's device, and the time-error
 * estimate carried through a run.
 *
 * The corrector (the step's implicit scheme, scheme.c) has the local error
 *   y(N + h) - y_c = C h^3 y''' + O(h^4),
 *   C = -1/12 (trapezoid rule), C = -(1 + om)^2 / (6 om (1 + 2 om)) (BDF2 with
 *   om = h / h1, h1 the block before; -2/9 for om = 1).
 * The explicit predictor of the wear (scheme.c), the quadratic through
 * w(N - h1), w(N) with the slope w'(N) = 2 K_w |s| p of the committed
 * state (Hermite), has
 * y(N + h) - y_p = Cp h^3 y''', Cp = (1 + h1/h)/6, so y_c - y_p =
 * (Cp - C) h^3 y''' and the corrector's local error is
 *   le = C / (Cp - C) (w_c - w_p)
 * with no extra solve. On the first step of a run (no w(N - h1)) the
 * predictor is w(N) + h w'(N), of first order, and |w_c - w_p| itself is
 * taken: an overestimate that keeps the first block small.
 *
 * The wear is the one differential unknown; p and a are algebraic (the
 * contact problem given the wear), and, as a DAE integrator may (IDA's
 * suppressalg), only the wear enters the error test: the L1 norm of its
 * local error against rtol W + atol (a - c*). L1, because the wear front
 * at the edge changes steeply with N at a few nodes without weighing on W;
 * the nodes at the moving edge, whose wear jumps with the mesh's discrete
 * events, are tested only against EDGE_SLACK times the tolerance (and
 * estimated in full).
 *
 * The local errors of the algebraic unknowns, for the estimates only:
 * p's at each fixed node as the contact problem's first-order response to
 * the wear's local error (fw_contact_response: one solve with the Newton
 * matrix's factors, as an implicit integrator reuses its Newton matrix).
 * The share le_W / |delta W| (at most 1) of the step's change, the
 * estimate p had before, was 0.02 to 0.5 of the true time error at N <=
 * 1e4 in 146 of 222 rows of the estimate table: the wear's error moves the
 * pressure far more than it moves W. a's is the larger of that share of
 * its change and Milne's device with the quadratic through the last three
 * states (Cp h^3 = h (h + h1)(h + h1 + h2) / 6); the response's change of a
 * was measured too, and was below the true error in 110 of 225 rows.
 * a's Milne estimate also sees the small jumps of a when a node joins the
 * unknowns (no time error): at tight tolerances it overestimates (measured
 * up to 100x at rtol 1e-5), but it does not miss the error of a that the
 * edge's wear makes, which W's share does at loose ones.
 *
 * Carried estimate: errors made early in the running-in fade as the state
 * approaches the asymptote, at the rate the solution itself settles. Over a
 * step the carried error is multiplied by rho = (v(N + h) / v(N))^(2h / (h +
 * h1)) (capped at 1), v the mean rate of change of the quantity over a step
 * (the exponent turns the ratio over the distance of the steps' midpoints
 * into one over h), and the step's local error added. The wear's is carried
 * at each fixed node, at that node's own rate: the largest local errors
 * are at the moving edge, where the wear changes fastest, and one estimate
 * for the whole field carried at the edge's rate was 20 to 200 times the
 * true error inside the contact. */
#include <math.h>
#include "fw_integ.h"

/* The nodes left out of the error test still count once their error
 * passes this many tolerances: the edge's jumps do not hold the blocks
 * back, but do not grow unchecked either. */
#define EDGE_SLACK 3.0

/* Widen [lo, hi] by the nodes that changed status between the active
 * counts m0 and m1, and the node before them. */
static void joined(int m0, int m1, int *lo, int *hi) {
  if (m0 == m1) return;
  int a = (m0 < m1 ? m0 : m1) - 1, b = m0 < m1 ? m1 : m0;
  if (a < *lo) *lo = a;
  if (b > *hi) *hi = b;
}

static double ratio(double num, double den) {
  if (den > 0) return num / den;
  return num > 0 ? HUGE_VAL : 0.0;
}

/* Milne's device for y with the quadratic through the last three states. */
static double milne3(const fw_history *hs, double h, double C, double y,
                     double y0, double y1, double y2) {
  double h1 = hs->dN[0], h2 = hs->dN[1], Ch = C * h * h * h;
  double Cp = h * (h + h1) * (h + h1 + h2) / 6.0;
  double yp = (h + h1 + h2) * (h + h1) / ((h1 + h2) * h1) * y0 -
              h * (h + h1 + h2) / (h1 * h2) * y1 +
              h * (h + h1) / (h2 * (h1 + h2)) * y2;
  return fabs(Ch / (Cp - Ch) * (y - yp));
}

double fw_step_error_tol(const fw_integ *ig, const fw_disc *d, double W,
                         double a) {
  return ig->rtol * W + ig->atol_w * (a - d->cstar);
}

double fw_step_error_local(const fw_integ *ig, fw_disc *d,
                           const fw_step_coef *k, const fw_fields *tr,
                           double h, fw_estimates *e) {
  const fw_fields *cs = ig->cur, *cp = ig->hist.past[0];
  const fw_history *hs = &ig->hist;
  int M = d->mesh.M;
  double C = k->C, *le = ig->lerr;
  double f = 1, ew1 = 0, ew_all = 0;
  if (k->Cp != 0) f = fabs(C / (k->Cp - C));
  /* The error test leaves out the fixed nodes whose wear is not solved
   * for but stepped after the solve from the interpolated pressure (passive:
   * beyond the last unknown, in the edge element), and a node that joins or
   * leaves the unknowns (its wear changes how it is computed, a jump of the
   * mesh, not of N), with the node before it, for that step and the next
   * (whose predictor still spans the jump), up to EDGE_SLACK tolerances.
   * The estimates keep them all. */
  int lo = M + 1, hi = -1;
  joined(cs->m, tr->m, &lo, &hi);
  if (hs->n >= 1) joined(cp->m, cs->m, &lo, &hi);
  int passive = tr->m < cs->m ? tr->m : cs->m;
  const fw_fields *past[FW_SCHEME_PAST] = {cs, cp, hs->past[1]};
  for (int i = 0; i <= M; i++) {
    double wp = k->pr * h * fw_fields_rate(d, cs, i);
    for (int j = 0; j < k->np; j++) wp += k->pw[j] * past[j]->w[i];
    le[i] = f * (tr->w[i] - wp);
    e->err_w[i] = fabs(le[i]);
    double e1 = fabs(le[i]) * fw_fields_node_width(d, i);
    ew_all += e1;
    if ((i < lo || i > hi) && i < passive) ew1 += e1;
  }
  e->err_W = fabs(fw_fields_volume(d, le, tr->a));
  /* the share of the step's change of W that is error, at most all of it
   * (near the steady state W hardly changes and a, p only jitter) */
  double share = fmin(1.0, ratio(e->err_W, fabs(tr->W - cs->W)));
  e->err_a = share * fabs(tr->a - cs->a);
  /* p's, node by node: the contact problem's response to the wear's local
   * error (or, without the factors, the share of the node's change) */
  double *ep = e->err_p, da;
  for (int i = 0; i <= M; i++) ep[i] = i < passive ? le[i] : 0;
  int resp = fw_contact_response(d, tr, ep, &da);
  for (int i = 0; i <= M; i++)
    ep[i] = resp ? share * fabs(tr->p[i] - cs->p[i]) : fabs(ep[i]);
  if (hs->n >= 2)
    e->err_a = fmax(e->err_a, milne3(hs, h, C, tr->a, cs->a, cp->a,
                                     hs->past[1]->a));
  double tol = fw_step_error_tol(ig, d, tr->W, tr->a);
  return fmax(ratio(ew1, tol), ratio(ew_all, EDGE_SLACK * tol));
}

/* Decay of the carried error over a step of h after one of h1 (none where
 * the rate did not fall: the power is then at least 1). */
static double decay(double v_new, double v_old, double h, double h1) {
  if (!(v_old > 0) || !(h1 > 0) || !(v_new < v_old)) return 1.0;
  return fmin(1.0, pow(v_new / v_old, 2.0 * h / (h + h1)));
}

void fw_step_error_carry(const fw_integ *ig, const fw_fields *tr, double h,
                         fw_estimates *e) {
  const fw_fields *cs = ig->cur;
  const fw_estimates *ce = &ig->est;
  double h1 = ig->hist.dN[0];
  e->vel_a = fabs(tr->a - cs->a) / h;
  e->vel_W = fabs(tr->W - cs->W) / h;
  e->err_a += decay(e->vel_a, ce->vel_a, h, h1) * ce->err_a;
  e->err_W += decay(e->vel_W, ce->vel_W, h, h1) * ce->err_W;
  for (int i = 0; i <= ig->M; i++) { /* each node at its own rate */
    e->vel_w[i] = fabs(tr->w[i] - cs->w[i]) / h;
    e->err_w[i] += decay(e->vel_w[i], ce->vel_w[i], h, h1) * ce->err_w[i];
    e->vel_p[i] = fabs(tr->p[i] - cs->p[i]) / h;
    e->err_p[i] += decay(e->vel_p[i], ce->vel_p[i], h, h1) * ce->err_p[i];
  }
}
