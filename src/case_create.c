/* Making a case (fw_case.h): the profile and its closed forms or
 * quadratures (the stick zone, the asymptotic state), the mesh, the
 * integrator's memory and the initial contact; and destroying it. Internal
 * lengths are scaled by the closed-form a(0) (fw_base.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fw_case.h"

#define XMAX_MARGIN 1.05 /* mesh end over a_inf ... */

/* The scaled constants, the stick zone and the asymptotic state. */
static int constants(fw_case *c, char *msg) {
  const fw_model *m = &c->model;
  fw_disc *d = &c->disc;
  double L = c->a0, L2 = L * L;
  d->P = m->P / L2;
  d->Q = m->Q / L2;
  d->Kw = m->Kw * L;
  d->kappa = m->kappa * L;
  d->kt = m->kt * L;
  d->gamma = m->gamma;
  d->Lx = L * m->Lx;
  /* Q* = 0 (Q-bar = P-bar exactly): no slip, so no wear ever; the state
   * stays the initial contact, c* = a_inf = a(0), W = 0 (exact, no solve) */
  d->no_slip = m->Q == m->P;
  if (d->no_slip) {
    d->cstar = d->a_inf = 1.0;
    d->W_inf_removed = 0.0;
    return FW_OK;
  }
  const fw_profile_ops *ops = d->prof.ops;
  int st = ops->halfwidth(d->prof.data, d->Q, &d->cstar, msg);
  if (!st)
    st = ops->asym_solve(d->prof.data, d->P, d->Q, d->cstar, &d->a_inf,
                         &d->W_inf_removed, msg);
  return st;
}

/* q* at the stick-zone nodes and the removed wear's limit (5.7) at the
 * slip-zone nodes. */
static int nodal(fw_disc *d, char *msg) {
  const fw_profile_ops *ops = d->prof.ops;
  const double *X = d->mesh.X;
  int M = d->mesh.M, ic = d->mesh.ic, st = FW_OK;
  d->qstar = calloc((size_t)M + 1, sizeof *d->qstar);
  d->winf = calloc((size_t)M + 1, sizeof *d->winf);
  if (!d->qstar || !d->winf)
    return fw_error(msg, FW_ERR_NOMEM, "out of memory (%d nodes)", M + 1);
  for (int i = 0; i < ic && !st; i++)
    st = ops->pressure(d->prof.data, X[i], d->cstar, &d->qstar[i], msg);
  for (int i = ic + 1; i <= M && !d->no_slip && !st; i++)
    st = ops->asym_wear_removed(d->prof.data, X[i], d->P, d->Q, d->cstar,
                                d->a_inf, &d->winf[i], msg);
  return st;
}

/* N = 0: the wear-free contact from pi-bar(x, a(0)) as first guess. */
static int initial_contact(fw_case *c, char *msg) {
  fw_disc *d = &c->disc;
  fw_integ *ig = &c->integ;
  const double *X = d->mesh.X;
  fw_fields *tr = ig->trial;
  int st;
  d->edge = FW_EDGE_FRACTION * d->mesh.h_travel;
  d->edge0 = fmin(d->edge, FW_EDGE0_FRACTION * d->mesh.h_a0);
  double b = fw_disc_b(d, 1.0);
  tr->a = 1.0;
  tr->m = 0;
  while (X[tr->m] < b) tr->m++;
  if (tr->m < 1 || d->edge >= 1.0)
    return fw_error(msg, FW_ERR_MESH,
                    "the edge element (%.3g of a(0)) is as long as the "
                    "contact at nodes = %d: raise nodes", d->edge,
                    c->model.nodes);
  for (int i = 0; i < tr->m; i++)
    if ((st = d->prof.ops->pressure(d->prof.data, X[i], 1.0, &tr->p[i],
                                    msg)))
      return st;
  if ((st = d->prof.ops->pressure(d->prof.data, b, 1.0, &tr->pb,
                                  msg)))
    return st;
  fw_stage none = {1, {0}, {ig->cur}, 0, 0}; /* w = 0 */
  if ((st = fw_stage_solve(d, &none, tr, 0.0, FW_NEWTON_TOL,
                           &ig->work.solver, msg)))
    return st;
  fw_integ_start(ig);
  c->a0_discrete = ig->cur->a;
  if (d->no_slip) { /* q = 0: (6.4) gives no slip, rounding aside */
    memset(ig->cur->s, 0, ((size_t)d->mesh.M + 1) * sizeof *ig->cur->s);
    ig->cur->sb = ig->cur->s_edge = 0.0;
  }
  return FW_OK;
}

static int setup(fw_case *c, const fw_gprofile *gp, char *msg) {
  const fw_model *m = &c->model;
  fw_disc *d = &c->disc;
  int st = fw_profile_create(gp, m->d, m->P, &d->prof, &c->a0, msg);
  if (!st) st = constants(c, msg);
  if (st) return st;
  double L = c->a0, dmesh = d->prof.d;
  if (!(dmesh < d->cstar)) dmesh = 0.0; /* the mesh needs d < c* */
  /* ... or, for a thin slip zone (Q* -> 0), a_inf plus the widening
   * a_inf - a(0), so that the travel segment is as fine as the slip zone;
   * without slip (a_inf = a(0)) room for the discrete a(0) */
  d->xmax = d->a_inf > 1.0 ? fmin(XMAX_MARGIN * d->a_inf, 2.0 * d->a_inf - 1.0)
                           : XMAX_MARGIN;
  double end = d->prof.ops->end(d->prof.data);
  if (end < d->xmax)
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "the profile table ends at x = %.6g, the case needs it "
                    "to x = %.6g (%.6g a_inf; a_inf = %.6g)",
                    end * L * m->Lx, d->xmax * L * m->Lx, d->xmax / d->a_inf,
                    d->a_inf * L * m->Lx);
  if ((st = fw_mesh_build(&d->mesh, m->nodes, m->refine, dmesh, d->cstar, d->xmax, msg)))
    return st;
  if ((st = nodal(d, msg))) return st;
  fw_integ *ig = &c->integ;
  if (fw_integ_alloc(ig, d->mesh.M) || fw_work_alloc(&d->wk, &d->mesh) ||
      fw_slip_setup(d))
    return fw_error(msg, FW_ERR_NOMEM, "out of memory (%d nodes)",
                    d->mesh.M + 1);
  ig->scheme = m->scheme;
  ig->rtol = m->rtol;
  ig->atol_w = m->atol / (L * L * m->Lw);
  return initial_contact(c, msg);
}

void fw_case_destroy(fw_case *c) {
  if (!c) return;
  fw_disc *d = &c->disc;
  fw_mesh_free(&d->mesh);
  fw_work_free(&d->wk);
  free(d->qstar);
  free(d->kqstar);
  free(d->winf);
  fw_profile_destroy(&d->prof);
  fw_integ_free(&c->integ);
  fw_case_destroy(c->fine);
  fw_case_destroy(c->coarse);
  free(c);
}

int fw_case_from_model(const fw_model *m, const fw_gprofile *gp,
                       fw_case **out, char *msg) {
  fw_case *c = calloc(1, sizeof *c);
  if (!c) return fw_error(msg, FW_ERR_NOMEM, "out of memory (case)");
  c->model = *m;
  int st = setup(c, gp, msg);
  if (st) {
    fw_case_destroy(c);
    return st;
  }
  *out = c;
  return FW_OK;
}

int fw_case_create(fw_params *prm, fw_case **out) {
  if (!out) return FW_ERR_NULL;
  *out = NULL;
  if (!prm) return FW_ERR_NULL;
  char *msg = fw_params_msgbuf(prm);
  fw_model m;
  int st = fw_params_to_model(prm, &m, msg);
  if (!st) st = fw_case_from_model(&m, fw_params_profile(prm), out, msg);
  if (!st) msg[0] = '\0';
  return st;
}

const char *fw_case_errmsg(const fw_case *c) {
  return c ? c->msg : "NULL case handle";
}
