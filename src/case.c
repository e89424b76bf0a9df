/* The API surface of a case: create (the closed forms, the mesh and the
 * initial contact), stepping, getters with the unit conversions, destroy.
 * Internal lengths are scaled by the closed-form a(0) (fw_internal.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fw_internal.h"

#define XMAX_MARGIN 1.05 /* mesh end over a_inf ... */

/* Q* = 0 (Q-bar = P-bar exactly): no slip, so no wear ever; the state stays
 * the initial contact, c* = a_inf = a(0), W = 0 (exact, no solve). */
int fw_case_no_slip(const fw_case *c) { return c->model.Q == c->model.P; }

void fw_case_idle(fw_case *c, double dN) {
  c->st.N += dN;
  c->st.dN_last = dN;
  c->st.steps++;
}

/* A general profile's share of setup: a(0) by quadrature (the length
 * scale), then the profile in the scaled units; d is the end of its flat
 * part (only the mesh uses it: a node there, as for (7.1)). */
static int general_scale(fw_case *c, char *msg) {
  int st = fw_gprofile_prepare(c->gp, 1.0, msg);
  if (!st) st = fw_general_halfwidth(c->gp, c->model.P, &c->a0, msg);
  if (!st) st = fw_gprofile_prepare(c->gp, c->a0, msg);
  /* the flat part lies in the stick zone, inside a(0) (scaled: 1) */
  c->model.d = st ? 0.0 : fw_gprofile_flat(c->gp, 1.0) * c->a0;
  return st;
}

/* The first guess of p(x, 0): pi-bar(x, a(0) = 1) by the closed form (C1)
 * or by quadrature (3.6). */
static int guess_pressure(fw_case *c, double x, double *p, char *msg) {
  if (!c->gp) {
    *p = fw_punch_pressure(x, 1.0, c->d);
    return FW_OK;
  }
  return fw_general_pressure(c->gp, x, 1.0, p, msg);
}

static int setup(fw_case *c, char *msg) {
  const fw_model *m = &c->model;
  int st = c->gp ? general_scale(c, msg)
                 : fw_halfwidth_solve(m->P, m->d, &c->a0, msg);
  if (st) return st;
  double L = c->a0, L2 = L * L;
  c->P = m->P / L2;
  c->d = m->d / L;
  c->Kw = m->Kw * L;
  c->kappa = m->kappa * L;
  c->kt = m->kt * L;
  c->gamma = m->gamma;
  double Q = m->Q / L2;
  if (fw_case_no_slip(c)) {
    c->cstar = c->a_inf = 1.0;
    c->W_inf_removed = 0.0;
  } else if (c->gp) {
    if ((st = fw_general_halfwidth(c->gp, Q, &c->cstar, msg)) ||
        (st = fw_gasym_solve(c->gp, c->P, Q, c->cstar, &c->a_inf,
                             &c->W_inf_removed, msg)))
      return st;
    if (!(c->d < c->cstar)) c->d = 0.0; /* the mesh needs d < c* */
  } else if ((st = fw_stick_solve(Q, c->d, &c->cstar, msg)) ||
             (st = fw_asym_solve(c->P, Q, c->d, c->cstar, &c->a_inf,
                                 &c->W_inf_removed, msg))) {
    return st;
  }
  /* ... or, for a thin slip zone (Q* -> 0), a_inf plus the widening
   * a_inf - a(0), so that the travel segment is as fine as the slip zone;
   * without slip (a_inf = a(0)) room for the discrete a(0) */
  c->xmax = c->a_inf > 1.0 ? fmin(XMAX_MARGIN * c->a_inf, 2.0 * c->a_inf - 1.0)
                           : XMAX_MARGIN;
  if (c->gp && fw_gprofile_end(c->gp) < c->xmax)
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "the profile table ends at x = %.6g, the case needs it "
                    "to x = %.6g (%.6g a_inf; a_inf = %.6g)",
                    fw_gprofile_end(c->gp) * L * m->Lx, c->xmax * L * m->Lx,
                    c->xmax / c->a_inf, c->a_inf * L * m->Lx);
  if ((st = fw_mesh_build(&c->mesh, m->nodes, c->d, c->cstar, c->xmax, msg)))
    return st;
  const double *X = c->mesh.X;
  int M = c->mesh.M, ic = c->mesh.ic;
  c->qstar = calloc((size_t)M + 1, sizeof *c->qstar);
  c->winf = calloc((size_t)M + 1, sizeof *c->winf);
  if (!c->qstar || !c->winf || fw_state_alloc(&c->st, M) ||
      fw_state_alloc(&c->trial, M) || fw_work_alloc(&c->wk, &c->mesh))
    return fw_error(msg, FW_ERR_NOMEM, "out of memory (%d nodes)", M + 1);
  for (int i = 0; i < ic; i++) {
    if (!c->gp)
      c->qstar[i] = fw_stick_qstar(X[i], c->cstar, c->d);
    else if ((st = fw_general_pressure(c->gp, X[i], c->cstar, &c->qstar[i],
                                       msg)))
      return st;
  }
  for (int i = ic + 1; i <= M && !fw_case_no_slip(c); i++) { /* (5.7) at the nodes */
    if (!c->gp)
      c->winf[i] = fw_asym_wear_removed(X[i], c->P, Q, c->d, c->cstar,
                                        c->a_inf);
    else if ((st = fw_gasym_wear_removed(c->gp, X[i], c->P, Q, c->cstar,
                                         c->a_inf, &c->winf[i], msg)))
      return st;
  }
  /* N = 0: the wear-free contact from pi-bar(x, a(0)) as first guess */
  c->edge = FW_EDGE_FRACTION * c->mesh.h_travel;
  fw_state *tr = &c->trial;
  tr->a = 1.0;
  tr->m = 0;
  while (X[tr->m] < 1.0 - c->edge) tr->m++;
  if (tr->m < 1)
    return fw_error(msg, FW_ERR_MESH,
                    "the edge element (%.3g of a(0)) is as long as the "
                    "contact at nodes = %d: raise nodes", c->edge,
                    m->nodes);
  for (int i = 0; i < tr->m; i++)
    if ((st = guess_pressure(c, X[i], &tr->p[i], msg))) return st;
  if ((st = guess_pressure(c, 1.0 - c->edge, &tr->pb, msg))) return st;
  memset(c->wk.bhist, 0, ((size_t)M + 1) * sizeof *c->wk.bhist); /* w = 0 */
  if ((st = fw_contact_solve(c, &c->st, tr, 0.0, 0.0, FW_NEWTON_TOL, msg))) return st;
  fw_state tmp = c->st;
  c->st = *tr;
  *tr = tmp;
  c->a0_discrete = c->st.a;
  if (fw_case_no_slip(c)) { /* q = 0: (6.4) gives no slip anywhere, rounding aside */
    memset(c->st.s, 0, ((size_t)M + 1) * sizeof *c->st.s);
    c->st.sb = c->st.s_edge = 0.0;
  }
  return FW_OK;
}

void fw_case_destroy(fw_case *c) {
  if (!c) return;
  fw_mesh_free(&c->mesh);
  fw_state_free(&c->st);
  fw_state_free(&c->trial);
  fw_work_free(&c->wk);
  free(c->qstar);
  free(c->winf);
  fw_case_destroy(c->fine);
  fw_gprofile_free(c->gp);
  free(c);
}

int fw_case_from_model(const fw_model *m, const fw_gprofile *gp,
                       fw_case **out, char *msg) {
  fw_case *c = calloc(1, sizeof *c);
  if (!c) return fw_error(msg, FW_ERR_NOMEM, "out of memory (case)");
  c->model = *m;
  int st = gp ? fw_gprofile_copy(gp, &c->gp, msg) : FW_OK;
  if (!st) st = setup(c, msg);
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

static int step(fw_case *c, double dN, int scheme) {
  if (!c) return FW_ERR_NULL;
  if (c->at_infinity)
    return fw_error(c->msg, FW_ERR_DOMAIN,
                    "the case is at N = infinity (the closed-form asymptote)");
  if (!(dN > 0) || !isfinite(c->st.N + dN))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "block dN = %g must be > 0 and N + dN = %g finite", dN,
                    c->st.N + dN);
  int st = FW_OK;
  if (fw_case_no_slip(c)) { /* nothing wears: only the cycles advance */
    fw_case_idle(c, dN);
  } else {
    st = fw_wear_step(c, dN, scheme);
  }
  /* a caller's profile function that failed is the reason, whatever the
   * solver made of the zeros it got instead */
  if (st && c->gp && c->gp->fail) st = fw_gprofile_status(c->gp, c->msg);
  if (!st) c->msg[0] = '\0';
  return st;
}

int fw_step_block(fw_case *c, double dN) {
  return step(c, dN, c ? c->model.scheme : 0);
}

int fw_step_cycle(fw_case *c) { return step(c, 1.0, FW_SCHEME_TRAPEZOID); }

/* ------------------------------------------------------------ getters */

/* Linear interpolation of v on ascending nodes t[0..n-1] at |x|; 0 beyond. */
static double interp(const double *t, const double *v, int n, double x) {
  double ax = fabs(x);
  if (ax >= t[n - 1]) return ax == t[n - 1] ? v[n - 1] : 0.0;
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (t[mid] <= ax) lo = mid; else hi = mid;
  }
  return v[lo] + (v[hi] - v[lo]) * (ax - t[lo]) / (t[hi] - t[lo]);
}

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
  const fw_state *s = &c->st;
  int m = s->m, nn = m + 2; /* nodes X_0..X_{m-1}, b, a */
  double *t = c->wk.t, *v = c->wk.row, *p = c->wk.pc, *q = c->wk.qc;
  fw_contact_nodes(c, s, t);
  fw_contact_values(s, s->p, s->pb, 0.0, p);
  for (int j = 0; j < nn; j++) /* no slip: q = 0 at Q = Q* = 0 */
    q[j] = fw_case_no_slip(c) ? 0.0 : p[j] - (j < m ? c->qstar[j] : 0.0);
  switch (field) { /* nodal values of the field on t */
  case FW_FIELD_PRESSURE: memcpy(v, p, (size_t)nn * sizeof *v); break;
  case FW_FIELD_SHEAR: memcpy(v, q, (size_t)nn * sizeof *v); break;
  case FW_FIELD_SLIP: fw_contact_values(s, s->s, s->sb, s->s_edge, v); break;
  case FW_FIELD_WEAR: case FW_FIELD_SIGMA_XX: break;
  default:
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown field %d", (int)field);
  }
  double L = c->a0, xs = 1.0 / (L * md->Lx), cs = c->cstar * L * md->Lx;
  for (size_t i = 0; i < n; i++) {
    double X = x[i] * xs;
    if (!isfinite(X))
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "x[%zu] = %g is too far out for this case's units", i,
                      x[i]);
    switch (field) {
    case FW_FIELD_PRESSURE:
      out[i] = fmax(0.0, interp(t, v, nn, X)) * L * md->Lp;
      break;
    case FW_FIELD_SHEAR: out[i] = interp(t, v, nn, X) * L * md->Lq; break;
    case FW_FIELD_SLIP:
      /* the stick zone by the c* the caller sees, so s(+-c*) = 0 exactly */
      out[i] = fabs(x[i]) <= cs ? 0.0 : interp(t, v, nn, X) * L * L * md->Ls;
      break;
    case FW_FIELD_WEAR:
      out[i] = interp(c->mesh.X, s->w, c->mesh.M + 1, X) * L * L * md->Lw;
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
  double L = c->a0, xs = 1.0 / (L * md->Lx), Q = md->Q / (L * L);
  double cs = c->cstar * L * md->Lx; /* c* as the caller sees it */
  for (size_t i = 0; i < n; i++) {
    /* which side of c* a point is on is decided in the caller's units; the
     * scaled point is kept on that side (scaling may move it by an ulp) */
    double ax = fabs(x[i]), X = x[i] * xs, r;
    int singular = ax == cs && !fw_case_no_slip(c);
    if (ax < cs && fabs(X) >= c->cstar)
      X = copysign(nextafter(c->cstar, 0.0), x[i]);
    if (ax > cs && fabs(X) <= c->cstar)
      X = copysign(nextafter(c->cstar, HUGE_VAL), x[i]);
    switch (field) {
    case FW_FIELD_PRESSURE:
      if (c->gp && (st = fw_gasym_pressure(c->gp, X, c->P, Q, c->cstar, &r,
                                           c->msg)))
        return st;
      if (!c->gp) r = fw_asym_pressure(X, c->P, Q, c->d, c->cstar);
      r = r * L * md->Lp;
      break;
    case FW_FIELD_SHEAR:
      r = fw_asym_shear(X, c->P, Q, c->cstar) * L * md->Lq;
      break;
    case FW_FIELD_SIGMA_XX:
      if (c->gp && fabs(X) < c->cstar) { /* -p_inf inside (5.6) */
        if ((st = fw_gasym_pressure(c->gp, X, c->P, Q, c->cstar, &r, c->msg)))
          return st;
        r = -r;
      } else {
        r = fw_asym_sigma(X, c->P, Q, c->d, c->cstar, md->mu);
      }
      r = r * L * md->Lp;
      break;
    case FW_FIELD_WEAR:
      singular = 0;
      if (c->gp && (st = fw_gasym_wear_removed(c->gp, X, c->P, Q, c->cstar,
                                               c->a_inf, &r, c->msg)))
        return st;
      if (!c->gp)
        r = fw_asym_wear_removed(X, c->P, Q, c->d, c->cstar, c->a_inf);
      r = r / (1.0 - c->gamma) * L * L * md->Lw;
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
  const fw_state *s = &c->st;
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
  case FW_SCALAR_C_STAR: *value = c->cstar * Lx; break;
  case FW_SCALAR_W: *value = c->st.W * LW; break;
  case FW_SCALAR_W_REMOVED:
    *value = (1.0 - c->gamma) * c->st.W * LW;
    break;
  case FW_SCALAR_A0: *value = Lx; break;
  case FW_SCALAR_A_INF: *value = c->a_inf * Lx; break;
  case FW_SCALAR_W_INF:
    *value = c->W_inf_removed / (1.0 - c->gamma) * LW;
    break;
  case FW_SCALAR_W_REMOVED_INF: *value = c->W_inf_removed * LW; break;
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
  case FW_SCALAR_DN_LAST: *value = s->dN_last; break;
  case FW_SCALAR_NEWTON_ITERS: *value = s->newton_iters; break;
  case FW_SCALAR_N_STEADY:
    if (!c->steady_found)
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "no steady state detected yet (N = %.6g); see "
                      "fw_advance_to_steady_state", s->N);
    *value = c->N_steady;
    break;
  case FW_SCALAR_STEPS: *value = (double)s->steps; break;
  case FW_SCALAR_REJECTED: *value = (double)c->rejected; break;
  case FW_SCALAR_ITERATIONS: *value = (double)c->iterations; break;
  case FW_SCALAR_FACTORIZATIONS: *value = (double)c->factorizations; break;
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
  size_t nn = (size_t)c->st.m + 2;
  *count = nn;
  if (x) {
    double Lx = c->a0 * c->model.Lx, *t = c->wk.t;
    fw_contact_nodes(c, &c->st, t);
    for (size_t j = 0; j < cap && j < nn; j++) x[j] = t[j] * Lx;
  }
  return FW_OK;
}
