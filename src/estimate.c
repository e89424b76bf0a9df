/* Error estimates of the results (fretwear.h, "errors"): the time part
 * carried by the step control (step_error.c), the mesh part by Richardson
 * extrapolation against a companion case on the same mesh with every
 * element split in two (2n elements, nested: FW_MESH_REFINE + 1) brought to
 * the same N. With y(n) - y = C h^k, the error of y(n) is
 * (y(n) - y(2n)) / (1 - 2^-k): 2 |y(n) - y(2n)| for k = 1, 4/3 of it for
 * k = 2 (a(0), W(N), a(N) near steady state). The estimate is the
 * first-order one times a factor of safety SAFETY = 1.5, as Roache's grid
 * convergence index puts one on Richardson's estimate (1.25 for three
 * meshes, 3 for two): the mesh errors of the running-in are not yet in
 * their asymptotic range at n = 50 to 100 (the observed order of p, q, w
 * on the nested meshes goes down to about 0.6). Measured over the estimate
 * table (README, "How good the error estimates are"): with 1.5 the mesh
 * parts of p, q, w and max p are within [1, 10] in every resolved pair;
 * with 1 they were below 1 in 59, 5, 17 and 6 pairs of 235, 235, 240, 120,
 * with 2 max p was above 10 in 15.
 *
 * Where y(n) and y(2n) agree by chance (an error that changes sign with n:
 * a(N) while the edge travels its first spacings, and a, W near steady
 * state when Q* nears mu P), that difference says nothing; the scalars
 * also take the difference to a second companion with the elements joined
 * in pairs (n/2, FW_MESH_REFINE - 1; an eighth of the run's cost), with
 * the second-order factor, |y(n/2) - y(n)| / 3, and the larger of the two
 * estimates. Where n/2 cannot run the case, the 2n estimate stands
 * alone. */
#include <math.h>
#include "fw_case.h"

#define SAFETY 1.5
#define RICHARDSON (SAFETY * 2.0)                /* 1 / (1 - 2^-1) */
#define RICHARDSON_COARSE (SAFETY * (1.0 / 3.0)) /* 1 / (2^2 - 1) */

int fw_estimate_mesh_error(fw_case *c) {
  if (!c) return FW_ERR_NULL;
  if (c->at_infinity) return FW_OK; /* closed forms: nothing to estimate */
  if (!c->fine) {
    fw_model m = c->model;
    if (2 * c->disc.mesh.M > FW_NODES_MAX)
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                      "the mesh-error companion needs 2n = %d elements, more "
                      "than %d; estimate at nodes <= %d",
                      2 * c->disc.mesh.M, FW_NODES_MAX, FW_NODES_MAX / 2);
    m.refine++; /* every element split in two: nested */
    const fw_profile *pr = &c->disc.prof;
    int st = fw_case_from_model(&m, pr->ops->definition(pr->data), &c->fine,
                                c->msg);
    if (st) return st;
  }
  int st = fw_advance(c->fine, c->integ.cur->N);
  if (st)
    return fw_error(c->msg, st, "mesh-error companion (2n elements): %s",
                    c->fine->msg);
  if (!c->coarse && c->disc.mesh.M / 2 >= FW_NODES_MIN) {
    fw_model m = c->model;
    m.refine--; /* pairs of elements joined */
    const fw_profile *pr = &c->disc.prof;
    char msg[FW_MSG_LEN];
    if (fw_case_from_model(&m, pr->ops->definition(pr->data), &c->coarse,
                           msg))
      c->coarse = NULL; /* n/2 cannot mesh the case: 2n alone */
  }
  if (c->coarse && fw_advance(c->coarse, c->integ.cur->N)) {
    fw_case_destroy(c->coarse); /* n/2 cannot run it: 2n alone */
    c->coarse = NULL;
  }
  c->msg[0] = '\0';
  return FW_OK;
}

static int known_kind(fw_case *c, fw_error_kind kind) {
  if (kind != FW_ERROR_TIME && kind != FW_ERROR_MESH && kind != FW_ERROR_TOTAL)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown error kind %d",
                    (int)kind);
  return FW_OK;
}

/* A known kind whose mesh part (if it has one) is available at this N. */
static int check_kind(fw_case *c, fw_error_kind kind) {
  int st = known_kind(c, kind);
  if (st) return st;
  if (kind != FW_ERROR_TIME && !c->at_infinity &&
      !(c->fine && c->fine->integ.cur->N == c->integ.cur->N))
    return fw_error(c->msg, FW_ERR_DOMAIN,
                    "no mesh-error estimate at N = %.6g: call "
                    "fw_estimate_mesh_error first", c->integ.cur->N);
  return FW_OK;
}

/* The time error of max p: the largest estimate at the node where p is
 * largest and its neighbours (the nodes the maximum may move to). */
static double p_max_time(const fw_case *c) {
  const fw_fields *f = c->integ.cur;
  const double *e = c->integ.est.err_p;
  int k = 0;
  for (int j = 1; j < f->m; j++)
    if (f->p[j] > f->p[k]) k = j;
  double r = e[k];
  if (k > 0) r = fmax(r, e[k - 1]);
  if (k + 1 <= c->disc.mesh.M) r = fmax(r, e[k + 1]);
  return r;
}

/* Time part of a scalar's estimate, in the case's units; -1: not a key with
 * an estimate. */
static double scalar_time(const fw_case *c, fw_scalar key) {
  const fw_estimates *s = &c->integ.est;
  const fw_model *md = &c->model;
  double L = c->a0, LW = L * L * L * md->LW;
  switch (key) {
  case FW_SCALAR_A: return s->err_a * L * md->Lx;
  case FW_SCALAR_W: return s->err_W * LW;
  case FW_SCALAR_W_REMOVED: return (1.0 - c->disc.gamma) * s->err_W * LW;
  case FW_SCALAR_P_MAX: return p_max_time(c) * L * md->Lp;
  case FW_SCALAR_N: case FW_SCALAR_C_STAR: case FW_SCALAR_A0:
  case FW_SCALAR_A_INF: case FW_SCALAR_W_INF: case FW_SCALAR_W_REMOVED_INF:
  case FW_SCALAR_A0_DISCRETE:
    return 0.0;
  default: return -1.0;
  }
}

int fw_get_scalar_error(fw_case *c, fw_scalar key, fw_error_kind kind,
                        double *err) {
  if (!c) return FW_ERR_NULL;
  if (!err) return fw_error(c->msg, FW_ERR_NULL, "err pointer is NULL");
  double et = scalar_time(c, key);
  if (et < 0)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "scalar key %d has no error estimate", (int)key);
  if (key == FW_SCALAR_A0_DISCRETE) { /* known exactly, at every N */
    int st = known_kind(c, kind);
    if (st) return st;
    *err = kind == FW_ERROR_TIME
               ? 0.0
               : fabs(c->a0_discrete - 1.0) * c->a0 * c->model.Lx;
    return FW_OK;
  }
  double value; /* an estimate only where the value itself is defined */
  int st = fw_get_scalar(c, key, &value);
  if (st || (st = check_kind(c, kind))) return st;
  if (c->at_infinity) { /* closed forms, to rounding */
    *err = 0;
    return FW_OK;
  }
  double em = 0;
  if (kind != FW_ERROR_TIME &&
      (key == FW_SCALAR_A || key == FW_SCALAR_W ||
       key == FW_SCALAR_W_REMOVED || key == FW_SCALAR_P_MAX)) {
    double vf, vc;
    if ((st = fw_get_scalar(c->fine, key, &vf))) return st;
    em = RICHARDSON * fabs(value - vf);
    if (c->coarse && !fw_get_scalar(c->coarse, key, &vc))
      em = fmax(em, RICHARDSON_COARSE * fabs(vc - value));
  }
  *err = kind == FW_ERROR_TIME ? et : kind == FW_ERROR_MESH ? em : et + em;
  return FW_OK;
}

int fw_get_field_error(fw_case *c, fw_field field, fw_error_kind kind,
                       size_t n, const double *x, double *out) {
  if (!c) return FW_ERR_NULL;
  int st = fw_case_check_points(c, n, x, out);
  if (st) return st;
  int timed = field == FW_FIELD_PRESSURE || field == FW_FIELD_SHEAR ||
              field == FW_FIELD_WEAR;
  if (!timed && field != FW_FIELD_SLIP && field != FW_FIELD_SIGMA_XX)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown field %d",
                    (int)field);
  if (!timed && kind != FW_ERROR_MESH)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "field %d has a mesh-error estimate only", (int)field);
  if ((st = check_kind(c, kind))) return st;
  const fw_estimates *s = &c->integ.est;
  const fw_model *md = &c->model;
  double L = c->a0, Lx = L * md->Lx;
  double a = c->integ.cur->a * Lx, ea = s->err_a * Lx, cs = c->disc.cstar * Lx;
  double et = field == FW_FIELD_SHEAR ? L * md->Lq : L * md->Lp;
  for (size_t i = 0; i < n; i++) {
    double ax = fabs(x[i]), t = 0, m = 0;
    if (c->at_infinity) {
      out[i] = 0;
      continue;
    }
    if (timed && field == FW_FIELD_WEAR) /* the nodes' own estimates */
      t = ax > cs && ax < a + ea
              ? fw_fields_interp(c->disc.mesh.M + 1, c->disc.mesh.X, s->err_w,
                                 ax / Lx) * L * L * md->Lw
              : 0;
    else if (timed)
      t = ax <= a + ea
              ? fw_fields_interp(c->disc.mesh.M + 1, c->disc.mesh.X, s->err_p,
                                 ax / Lx) * et
              : 0;
    if (kind != FW_ERROR_TIME) {
      double v, vf;
      if ((st = fw_get_field(c, field, 1, &x[i], &v)) ||
          (st = fw_get_field(c->fine, field, 1, &x[i], &vf))) {
        if (c->fine->msg[0]) fw_error(c->msg, st, "%s", c->fine->msg);
        return st;
      }
      m = RICHARDSON * fabs(v - vf);
    }
    out[i] = kind == FW_ERROR_TIME ? t : kind == FW_ERROR_MESH ? m : t + m;
  }
  return FW_OK;
}
