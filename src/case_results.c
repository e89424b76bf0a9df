/* The results of a case (fretwear.h): fields at the caller's points,
 * scalars, the nodes, the asymptotic state, with the unit conversions
 * (internal lengths are scaled by the closed-form a(0), fw_base.h). */
#include <math.h>
#include <string.h>
#include "fw_case.h"

int fw_case_check_points(fw_case *c, size_t n, const double *x,
                         const double *out) {
  if (n > 0 && (!x || !out))
    return fw_error(c->msg, FW_ERR_NULL, "x or out is NULL with n = %zu", n);
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "x[%zu] = %g is not finite",
                      i, x[i]);
  return FW_OK;
}

static int need_mu(fw_case *c, const char *what) {
  if (c->model.has_mu) return FW_OK;
  return fw_error(c->msg, FW_ERR_MISSING_PARAM,
                  "%s needs the friction coefficient mu, which this case was "
                  "not given", what);
}

int fw_get_field(fw_case *c, fw_field field, size_t n, const double *x,
                 double *out) {
  if (!c) return FW_ERR_NULL;
  int st = fw_case_check_points(c, n, x, out);
  if (st) return st;
  if (field == FW_FIELD_SIGMA_XX && (st = need_mu(c, "sigma_xx"))) return st;
  if (c->at_infinity) return fw_get_asymptotic_field(c, field, n, x, out);
  const fw_model *md = &c->model;
  const fw_fields *s = c->integ.cur;
  int m = s->m, nn = m + 2; /* nodes X_0..X_{m-1}, b, a */
  fw_work *wk = &c->disc.wk;
  double *t = wk->t, *v = wk->row, *p = wk->pc, *q = wk->qc;
  fw_fields_nodes(&c->disc, s, t);
  fw_fields_values(s, s->p, s->pb, 0.0, p);
  for (int j = 0; j < nn; j++) /* no slip: q = 0 at Q = Q* = 0 */
    q[j] = c->disc.no_slip ? 0.0 : p[j] - (j < m ? c->disc.qstar[j] : 0.0);
  switch (field) { /* nodal values of the field on t */
  case FW_FIELD_PRESSURE: memcpy(v, p, (size_t)nn * sizeof *v); break;
  case FW_FIELD_SHEAR: memcpy(v, q, (size_t)nn * sizeof *v); break;
  case FW_FIELD_SLIP: fw_fields_values(s, s->s, s->sb, s->s_edge, v); break;
  case FW_FIELD_WEAR: case FW_FIELD_SIGMA_XX: break;
  default:
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown field %d", (int)field);
  }
  double L = c->a0, xs = 1.0 / (L * md->Lx), cs = c->disc.cstar * L * md->Lx;
  for (size_t i = 0; i < n; i++) {
    double X = x[i] * xs;
    if (!isfinite(X))
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "x[%zu] = %g is too far out for this case's units", i,
                      x[i]);
    switch (field) {
    case FW_FIELD_PRESSURE:
      out[i] = fmax(0.0, fw_fields_interp(nn, t, v, X)) * L * md->Lp;
      break;
    case FW_FIELD_SHEAR: { /* Coulomb's |q| <= mu p with p as clipped:
                               nodal q = p in the slip zone, so a raw
                               p < 0 near the edge would give q < 0 */
      double pc = fmax(0.0, fw_fields_interp(nn, t, p, X));
      out[i] = fmax(-pc, fmin(pc, fw_fields_interp(nn, t, v, X))) * L * md->Lq;
      break;
    }
    case FW_FIELD_SLIP:
      /* the stick zone by the c* the caller sees, so s(+-c*) = 0 exactly */
      out[i] = fabs(x[i]) <= cs ? 0.0 : fw_fields_interp(nn, t, v, X) * L * L * md->Ls;
      break;
    case FW_FIELD_WEAR:
      /* the fixed mesh's interpolant, as W integrates it; nothing wore
       * beyond a(N), where the bodies never touched */
      out[i] = fabs(X) > s->a ? 0.0
                               : fw_fields_interp(c->disc.mesh.M + 1,
                                                c->disc.mesh.X, s->w, X) *
                                     L * L * md->Lw;
      break;
    default: /* FW_FIELD_SIGMA_XX */
      out[i] = fw_stress_sigma_xx(m + 1, t, p, q, md->mu, X) * L * md->Lp;
      break;
    }
    if (!isfinite(out[i]))
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "x[%zu] = %g: the field is not representable there", i,
                      x[i]);
  }
  return FW_OK;
}

int fw_get_pressure(fw_case *c, size_t n, const double *x, double *out) {
  return fw_get_field(c, FW_FIELD_PRESSURE, n, x, out);
}
int fw_get_shear(fw_case *c, size_t n, const double *x, double *out) {
  return fw_get_field(c, FW_FIELD_SHEAR, n, x, out);
}
int fw_get_slip(fw_case *c, size_t n, const double *x, double *out) {
  return fw_get_field(c, FW_FIELD_SLIP, n, x, out);
}
int fw_get_wear(fw_case *c, size_t n, const double *x, double *out) {
  return fw_get_field(c, FW_FIELD_WEAR, n, x, out);
}
int fw_get_sigma_xx(fw_case *c, size_t n, const double *x, double *out) {
  return fw_get_field(c, FW_FIELD_SIGMA_XX, n, x, out);
}

int fw_get_asymptotic_field(fw_case *c, fw_field field, size_t n,
                            const double *x, double *out) {
  if (!c) return FW_ERR_NULL;
  int st = fw_case_check_points(c, n, x, out);
  if (st) return st;
  if (field == FW_FIELD_SIGMA_XX && (st = need_mu(c, "sigma_inf"))) return st;
  const fw_model *md = &c->model;
  const fw_profile_ops *ops = c->disc.prof.ops;
  void *pd = c->disc.prof.data;
  double L = c->a0, xs = 1.0 / (L * md->Lx), P = c->disc.P, Q = c->disc.Q;
  double cs_ = c->disc.cstar, cs = cs_ * L * md->Lx; /* c* as the caller sees it */
  for (size_t i = 0; i < n; i++) {
    /* which side of c* a point is on is decided in the caller's units; the
     * scaled point is kept on that side (scaling may move it by an ulp) */
    double ax = fabs(x[i]), X = x[i] * xs, r;
    int singular = ax == cs && !c->disc.no_slip;
    if (ax < cs && fabs(X) >= cs_) X = copysign(nextafter(cs_, 0.0), x[i]);
    if (ax > cs && fabs(X) <= cs_) X = copysign(nextafter(cs_, HUGE_VAL), x[i]);
    switch (field) {
    case FW_FIELD_PRESSURE:
      if ((st = ops->asym_pressure(pd, X, P, Q, cs_, &r, c->msg))) return st;
      r = r * L * md->Lp;
      break;
    case FW_FIELD_SHEAR:
      r = fw_asym_shear(X, P, Q, cs_) * L * md->Lq;
      break;
    case FW_FIELD_SIGMA_XX:
      if (fabs(X) < cs_) { /* -p_inf inside (5.6) */
        if ((st = ops->asym_pressure(pd, X, P, Q, cs_, &r, c->msg))) return st;
        r = -r;
      } else {
        r = fw_asym_sigma(X, P, Q, c->disc.prof.d, cs_, md->mu);
      }
      r = r * L * md->Lp;
      break;
    case FW_FIELD_WEAR:
      singular = 0;
      if ((st = ops->asym_wear_removed(pd, X, P, Q, cs_, c->disc.a_inf, &r,
                                       c->msg)))
        return st;
      r = r / (1.0 - c->disc.gamma) * L * L * md->Lw;
      break;
    case FW_FIELD_SLIP:
      singular = 0;
      r = 0.0;
      break;
    default:
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown field %d",
                      (int)field);
    }
    if (singular || !isfinite(r))
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "x[%zu] = %.17g: the asymptotic field is unbounded at "
                      "x = +-c*", i, x[i]);
    out[i] = r;
  }
  return FW_OK;
}

int fw_get_scalar(fw_case *c, fw_scalar key, double *value) {
  if (!c) return FW_ERR_NULL;
  if (!value) return fw_error(c->msg, FW_ERR_NULL, "value pointer is NULL");
  const fw_model *md = &c->model;
  const fw_fields *s = c->integ.cur;
  double L = c->a0, Lx = L * md->Lx, LW = L * L * L * md->LW;
  double pmax = 0, pmin = HUGE_VAL;
  if (c->at_infinity) { /* the closed-form asymptote */
    switch (key) {
    case FW_SCALAR_N: *value = HUGE_VAL; return FW_OK;
    case FW_SCALAR_A: key = FW_SCALAR_A_INF; break;
    case FW_SCALAR_W: key = FW_SCALAR_W_INF; break;
    case FW_SCALAR_W_REMOVED: key = FW_SCALAR_W_REMOVED_INF; break;
    case FW_SCALAR_P_MAX:
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "p_inf is unbounded at x = +-c*: no maximum");
    case FW_SCALAR_P_MIN_RAW: *value = 0; return FW_OK;
    default: break;
    }
  }
  switch (key) {
  case FW_SCALAR_N: *value = s->N; break;
  case FW_SCALAR_A: *value = s->a * Lx; break;
  case FW_SCALAR_C_STAR: *value = c->disc.cstar * Lx; break;
  case FW_SCALAR_W: *value = s->W * LW; break;
  case FW_SCALAR_W_REMOVED:
    *value = (1.0 - c->disc.gamma) * s->W * LW;
    break;
  case FW_SCALAR_A0: *value = Lx; break;
  case FW_SCALAR_A_INF: *value = c->disc.a_inf * Lx; break;
  case FW_SCALAR_W_INF:
    *value = c->disc.W_inf_removed / (1.0 - c->disc.gamma) * LW;
    break;
  case FW_SCALAR_W_REMOVED_INF: *value = c->disc.W_inf_removed * LW; break;
  case FW_SCALAR_P_MAX:
  case FW_SCALAR_P_MIN_RAW:
    for (int j = 0; j <= s->m; j++) {
      double pj = j < s->m ? s->p[j] : s->pb;
      pmax = fmax(pmax, pj);
      pmin = fmin(pmin, pj);
    }
    *value = (key == FW_SCALAR_P_MAX ? pmax : fmin(pmin, 0.0)) * L * md->Lp;
    break;
  case FW_SCALAR_A0_DISCRETE: *value = c->a0_discrete * Lx; break;
  case FW_SCALAR_DN_LAST: *value = c->integ.hist.dN[0]; break;
  case FW_SCALAR_NEWTON_ITERS: *value = s->newton_iters; break;
  case FW_SCALAR_N_STEADY:
    if (!c->integ.steady.found)
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "no steady state detected yet (N = %.6g); see "
                      "fw_advance_to_steady_state", s->N);
    *value = c->integ.steady.N_steady;
    break;
  case FW_SCALAR_STEPS: *value = (double)c->integ.work.steps; break;
  case FW_SCALAR_NODES: *value = c->disc.mesh.M; break;
  case FW_SCALAR_REJECTED: *value = (double)c->integ.work.rejected; break;
  case FW_SCALAR_ITERATIONS:
    *value = (double)c->integ.work.solver.iterations;
    break;
  case FW_SCALAR_FACTORIZATIONS:
    *value = (double)c->integ.work.solver.factorizations;
    break;
  default:
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown scalar key %d",
                    (int)key);
  }
  return FW_OK;
}

int fw_get_cycles(fw_case *c, double *N) {
  return fw_get_scalar(c, FW_SCALAR_N, N);
}
int fw_get_half_width(fw_case *c, double *a) {
  return fw_get_scalar(c, FW_SCALAR_A, a);
}
int fw_get_stick_half_width(fw_case *c, double *c_star) {
  return fw_get_scalar(c, FW_SCALAR_C_STAR, c_star);
}
int fw_get_wear_volume(fw_case *c, double *W) {
  return fw_get_scalar(c, FW_SCALAR_W, W);
}
int fw_get_removed_volume(fw_case *c, double *W_removed) {
  return fw_get_scalar(c, FW_SCALAR_W_REMOVED, W_removed);
}

int fw_get_nodes(fw_case *c, size_t cap, double *x, size_t *count) {
  if (!c) return FW_ERR_NULL;
  if (!count) return fw_error(c->msg, FW_ERR_NULL, "count pointer is NULL");
  if (c->at_infinity)
    return fw_error(c->msg, FW_ERR_DOMAIN,
                    "the case is at N = infinity: the closed form has no mesh");
  size_t nn = (size_t)c->integ.cur->m + 2;
  *count = nn;
  if (x) {
    double Lx = c->a0 * c->model.Lx, *t = c->disc.wk.t;
    fw_fields_nodes(&c->disc, c->integ.cur, t);
    for (size_t j = 0; j < cap && j < nn; j++) x[j] = t[j] * Lx;
  }
  return FW_OK;
}
