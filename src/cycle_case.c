/* The glue between a case and the cycle modules: the one place that reads
 * a case's internal state (nodes, p, q at Q*, the wear, the profile, c*,
 * mu, the units) for the tractions over the load cycle (cycle.c) and the
 * stresses below the surface (subsurface.c), and the API calls on them.
 *
 * The worn gap of the contact equation (6.2) is f(x) + (1 - gamma) w +
 * kappa gamma w p; p does not change over the cycle, so the bounded p' of
 * the cycle solve (6.2) with exactly that gap and the normal third-body
 * term is handled exactly. The tangential third-body term (k_t in (6.4))
 * is not: where the contact sticks again during the cycle (c* < |x| < c')
 * the layer's shear compliance makes the stick condition depend on q, and
 * the superposition fails; such cases are refused, except at N = infinity,
 * where the slip zones carry no pressure (so no shear) and the stick zone
 * no wear: the layer is nowhere loaded, and the cycle is the one of
 * gamma = 0.
 *
 * At N = infinity the tractions are p_inf = pi(x, c*) + B / sqrt(c*^2 -
 * x^2) and q_inf = B / sqrt(c*^2 - x^2) (q-bar), B = (P-bar - Q-bar)/pi
 * ((5.1), (5.4), C2); the slip zones carry nothing, so every bounded p' of
 * half-width c' > c* is p_inf itself and the branch reduces to the limit
 * c' -> c*: p' = p_c* + (1 + r)/2 (p_inf - p_c*), q = r q_inf. The 1/sqrt
 * parts are integrated in closed form, pi(x, c*) on the mesh nodes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_integration.h>
#include "fw_cycle.h"
#include "fw_case.h"

typedef struct {
  fw_case *c;
  int nt;
  double *t, *p, *qs, *ps, *e;
  fw_cycle_input in;
  fw_cycle_work *w;
  int infinite;
  double B; /* N = infinity: the coefficient of the 1/sqrt parts (q-bar) */
} ctx;

static double profile(double x, void *user) {
  const fw_profile *pr = user;
  return pr->ops->f(pr->data, x);
}

static void ctx_close(ctx *k) {
  free(k->t);
  fw_cycle_work_free(k->w);
  memset(k, 0, sizeof *k);
}

static int ctx_open(fw_case *c, ctx *k) {
  memset(k, 0, sizeof *k);
  k->c = c;
  if (c->disc.gamma > 0 && c->disc.kt > 0 && !c->at_infinity) {
    /* the key in the caller's units: in SI kt = Lp / kt_bar (Lp = pi E* / 2) */
    int si = c->model.units == FW_UNITS_SI;
    return fw_error(c->msg, FW_ERR_DOMAIN,
                    "the load cycle with gamma = %g and a tangential "
                    "third-body stiffness (%s = %g%s) is not computed: the "
                    "layer's shear compliance breaks the superposition",
                    c->disc.gamma, si ? "kt" : "kt_bar",
                    si ? c->model.Lp / c->model.kt : c->model.kt,
                    si ? " Pa" : "");
  }
  const fw_fields *s = c->integ.cur;
  int ic = c->disc.mesh.ic;
  k->infinite = c->at_infinity;
  k->nt = k->infinite ? ic + 1 : s->m + 2;
  int nt = k->nt;
  k->t = malloc(5 * (size_t)nt * sizeof *k->t);
  if (!k->t) return fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
  k->p = k->t + nt;
  k->qs = k->p + nt;
  k->ps = k->qs + nt;
  k->e = k->ps + nt;
  if (k->infinite) {
    memcpy(k->t, c->disc.mesh.X, (size_t)nt * sizeof *k->t);
    for (int j = 0; j < nt; j++) {
      k->p[j] = k->ps[j] = j < ic ? c->disc.qstar[j] : 0.0;
      k->qs[j] = k->e[j] = 0.0;
    }
    k->B = c->disc.no_slip ? 0.0
                              : (c->disc.P - c->model.Q / (c->a0 * c->a0)) / M_PI;
    return FW_OK;
  }
  fw_fields_nodes(&c->disc, s, k->t);
  fw_fields_values(s, s->p, s->pb, 0.0, k->p);
  fw_fields_values(s, s->w, s->wb, 0.0, k->e);
  for (int j = 0; j < nt; j++) {
    k->ps[j] = j < ic ? c->disc.qstar[j] : 0.0;
    k->qs[j] = c->disc.no_slip ? 0.0 : k->p[j] - k->ps[j];
    k->e[j] = (1 - c->disc.gamma) * k->e[j] + c->disc.kappa * c->disc.gamma * k->e[j] * k->p[j];
  }
  double Qs = 0;
  for (int j = 0; j + 1 < nt; j++)
    Qs += (k->qs[j] + k->qs[j + 1]) * (k->t[j + 1] - k->t[j]);
  fw_cycle_input in = {nt, k->t, k->p, k->qs, k->ps, k->e, profile,
                       &c->disc.prof,
                       ic, c->disc.P, Qs};
  k->in = in;
  if (fw_cycle_work_create(&k->in, &k->w))
    return fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
  return FW_OK;
}

/* p' of the unloading branch at r into b (b->v has nt entries). */
static int ctx_bounded(ctx *k, double r, fw_cycle_bounded *b) {
  if (k->infinite) { /* none: the shear is r q_inf (top of the file) */
    b->c = 0.0;
    b->k = 0;
    return FW_OK;
  }
  return fw_cycle_bounded_solve(&k->in, k->w, r, b, k->c->msg);
}

static int check_branch(fw_case *c, fw_branch branch, double r) {
  if (branch != FW_BRANCH_UNLOAD && branch != FW_BRANCH_RELOAD)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT, "unknown branch %d",
                    (int)branch);
  if (!(r >= -1 && r <= 1))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "load_ratio = %.17g is outside [-1, 1]", r);
  return FW_OK;
}

int fw_cycle_get_shear(fw_case *c, fw_branch branch, double load_ratio,
                       size_t n, const double *x, double *out) {
  if (!c) return FW_ERR_NULL;
  int st = check_branch(c, branch, load_ratio);
  if (!st) st = fw_case_check_points(c, n, x, out);
  if (st) return st;
  ctx k;
  if ((st = ctx_open(c, &k))) {
    ctx_close(&k);
    return st;
  }
  double sign = branch == FW_BRANCH_UNLOAD ? 1.0 : -1.0;
  double r = sign * load_ratio, L = c->a0, xs = 1.0 / (L * c->model.Lx);
  double cs = c->disc.cstar * L * c->model.Lx;
  double *v = malloc((size_t)k.nt * sizeof *v);
  fw_cycle_bounded b = {0, 0, v};
  if (!v) st = fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
  if (!st) st = ctx_bounded(&k, r, &b);
  for (size_t i = 0; i < n && !st; i++) {
    double X = x[i] * xs, q;
    if (k.infinite) {
      if (fabs(x[i]) == cs && k.B > 0)
        st = fw_error(c->msg, FW_ERR_DOMAIN,
                      "x[%zu] = %.17g: q_inf is unbounded at x = +-c*", i,
                      x[i]);
      q = fabs(x[i]) < cs ? r * k.B / sqrt((c->disc.cstar - fabs(X)) *
                                           (c->disc.cstar + fabs(X)))
                          : 0.0;
    } else {
      q = fw_cycle_shear_at(&k.in, &b, X);
    }
    out[i] = sign * q * L * c->model.Lq;
    if (!st && !isfinite(out[i]))
      st = fw_error(c->msg, FW_ERR_DOMAIN,
                    "x[%zu] = %g: the shear is not representable there", i,
                    x[i]);
  }
  free(v);
  ctx_close(&k);
  if (!st) c->msg[0] = '\0';
  return st;
}

/* The points of a stress call: finite, z >= 0, representable scaled. */
static int check_stress_points(fw_case *c, double nu, size_t n,
                               const double *x, const double *z,
                               const double *out) {
  if (n > 0 && (!x || !z || !out))
    return fw_error(c->msg, FW_ERR_NULL, "x, z or out is NULL with n = %zu",
                    n);
  if (!c->model.has_mu)
    return fw_error(c->msg, FW_ERR_MISSING_PARAM,
                    "stresses need the friction coefficient mu, which this "
                    "case was not given");
  if (!(nu > -1 && nu < 0.5))
    return fw_error(c->msg, FW_ERR_BAD_PARAM,
                    "nu = %g is outside (-1, 0.5)", nu);
  double s = 1.0 / (c->a0 * c->model.Lx), cs = c->disc.cstar * c->a0 * c->model.Lx;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(x[i]) || !isfinite(z[i]))
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                      "point %zu (x = %g, z = %g) is not finite", i, x[i],
                      z[i]);
    if (z[i] < 0)
      return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                      "z[%zu] = %g < 0: the depth into the lower body must "
                      "be >= 0", i, z[i]);
    if (!isfinite(x[i] * s) || !isfinite(z[i] * s))
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "point %zu (x = %g, z = %g) is too far out for this "
                      "case's units", i, x[i], z[i]);
    if (c->at_infinity && z[i] == 0 && fabs(x[i]) == cs &&
        !c->disc.no_slip)
      return fw_error(c->msg, FW_ERR_DOMAIN,
                      "point %zu (x = %.17g, z = 0): the stresses at N = "
                      "infinity are unbounded at x = +-c*", i, x[i]);
  }
  return FW_OK;
}

/* Stresses at the points for nb instants: bounded p' b[j] of the
 * unloading branch at r[j]; the reloading branch at -r[j] is the same
 * with the shear negated. out[((i * 2 + branch) * nb + j) * 4 + k]. */
static int stress_points(ctx *k, int nb, const fw_cycle_bounded *b,
                         const double *r, double nu, size_t n,
                         const double *x, const double *z, double *out) {
  fw_case *c = k->c;
  double L = c->a0, xs = 1.0 / (L * c->model.Lx), S = L * c->model.Lp;
  double mu = c->model.mu, cs = c->disc.cstar;
  fw_sub_point pt;
  if (fw_sub_point_alloc(&pt, k->nt))
    return fw_error(c->msg, FW_ERR_NOMEM, "out of memory (stresses)");
  for (size_t i = 0; i < n; i++) {
    double X = x[i] * xs, Z = z[i] * xs;
    fw_sub_point_set(&pt, k->t, X, Z);
    double complex Pp, dPp, Pq, dPq, Pb, dPb, Ps = 0, dPs = 0;
    fw_sub_density(&pt, k->t, k->p, k->nt - 1, k->t[k->nt - 1], &Pp, &dPp);
    fw_sub_density(&pt, k->t, k->qs, k->nt - 1, k->t[k->nt - 1], &Pq, &dPq);
    if (k->infinite) {
      fw_sub_singular(pt.zeta, k->B, cs, &Ps, &dPs);
      Pp += Ps;
      dPp += dPs;
    }
    for (int j = 0; j < nb; j++) {
      double complex Psi, dPsi;
      if (k->infinite) {
        Psi = mu * r[j] * Ps;
        dPsi = mu * r[j] * dPs;
      } else {
        fw_sub_density(&pt, k->t, b[j].v, b[j].k, b[j].c, &Pb, &dPb);
        Psi = mu * (Pq - 2.0 * Pp + 2.0 * Pb);
        dPsi = mu * (dPq - 2.0 * dPp + 2.0 * dPb);
      }
      for (int br = 0; br < 2; br++) {
        double sg = br == 0 ? 1.0 : -1.0, *o = out + ((i * 2 + br) * nb + j) * 4;
        fw_sub_stress(Z, Pp, dPp, sg * Psi, sg * dPsi, &o[0], &o[1], &o[2]);
        o[3] = nu * (o[0] + o[1]);
        for (int q = 0; q < 4; q++) {
          o[q] *= S;
          if (!isfinite(o[q])) {
            fw_sub_point_free(&pt);
            return fw_error(c->msg, FW_ERR_DOMAIN,
                            "point %zu (x = %g, z = %g): the stress is not "
                            "representable there", i, x[i], z[i]);
          }
        }
      }
    }
  }
  fw_sub_point_free(&pt);
  return FW_OK;
}

/* The unloading p' at r[0..nb-1] and the stresses (layout of
 * stress_points). */
static int stresses(fw_case *c, int nb, const double *r, double nu, size_t n,
                    const double *x, const double *z, double *out) {
  ctx k;
  int st = ctx_open(c, &k);
  fw_cycle_bounded *b = NULL;
  double *v = NULL;
  if (!st) {
    b = calloc((size_t)nb, sizeof *b);
    v = malloc((size_t)nb * (size_t)k.nt * sizeof *v);
    if (!b || !v) st = fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
  }
  for (int j = 0; j < nb && !st; j++) {
    b[j].v = v + (size_t)j * k.nt;
    st = ctx_bounded(&k, r[j], &b[j]);
  }
  if (!st) st = stress_points(&k, nb, b, r, nu, n, x, z, out);
  free(b);
  free(v);
  ctx_close(&k);
  return st;
}

int fw_cycle_get_stress(fw_case *c, fw_branch branch, double load_ratio,
                        double nu, size_t n, const double *x, const double *z,
                        double *out) {
  if (!c) return FW_ERR_NULL;
  int st = check_branch(c, branch, load_ratio);
  if (!st) st = check_stress_points(c, nu, n, x, z, out);
  if (st) return st;
  double r = branch == FW_BRANCH_UNLOAD ? load_ratio : -load_ratio;
  double *tmp = malloc((8 * n + 1) * sizeof *tmp);
  if (!tmp) return fw_error(c->msg, FW_ERR_NOMEM, "out of memory (stresses)");
  st = stresses(c, 1, &r, nu, n, x, z, tmp);
  for (size_t i = 0; i < n && !st; i++)
    memcpy(out + 4 * i, tmp + (i * 2 + (size_t)branch) * 4, 4 * sizeof *out);
  free(tmp);
  if (!st) c->msg[0] = '\0';
  return st;
}

int fw_cycle_get_stress_history(fw_case *c, size_t M, double nu, size_t n,
                                const double *x, const double *z,
                                double *out) {
  if (!c) return FW_ERR_NULL;
  if (M < 2 || M > 100000)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "M = %zu instants per branch: need 2 to 100000", M);
  int st = check_stress_points(c, nu, n, x, z, out);
  if (st) return st;
  double *r = malloc(M * sizeof *r);
  if (!r) return fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
  for (size_t j = 0; j < M; j++)
    r[j] = j + 1 == M ? -1.0 : 1.0 - 2.0 * (double)j / (double)(M - 1);
  st = stresses(c, (int)M, r, nu, n, x, z, out);
  free(r);
  if (!st) c->msg[0] = '\0';
  return st;
}

/* ------------------------------------------------------------ fatigue */

/* E = 2 (1 - nu^2) E* in the case's stress unit (E* = 2 Lp / pi). */
static double youngs_modulus(const fw_case *c, double nu) {
  return 2 * (1 - nu * nu) * 2 * c->model.Lp / M_PI;
}

static int check_constants(fw_case *c, const fw_fatigue_constants *k) {
  const unsigned all = FW_FATIGUE_SWT | FW_FATIGUE_FINDLEY |
                       FW_FATIGUE_FATEMI_SOCIE;
  if (!k) return fw_error(c->msg, FW_ERR_NULL, "constants pointer is NULL");
  if (k->criteria == 0 || (k->criteria & ~all))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "criteria = %u: no criterion or unknown bits", k->criteria);
  if ((k->criteria & FW_FATIGUE_FINDLEY) && !isfinite(k->k_findley))
    return fw_error(c->msg, FW_ERR_MISSING_PARAM,
                    "Findley needs k_findley (given: %g)", k->k_findley);
  if ((k->criteria & FW_FATIGUE_FATEMI_SOCIE) &&
      (!isfinite(k->k_fs) || !(k->sigma_y > 0) || !isfinite(k->sigma_y)))
    return fw_error(c->msg, FW_ERR_MISSING_PARAM,
                    "Fatemi-Socie needs k_fs and sigma_y > 0 (given: k_fs = "
                    "%g, sigma_y = %g)", k->k_fs, k->sigma_y);
  return FW_OK;
}

/* The history of the points in blocks of at most BLOCK points. */
#define BLOCK 256

int fw_fatigue_parameters(fw_case *c, const fw_fatigue_constants *k,
                          size_t M, size_t n, const double *x,
                          const double *z, double *out) {
  if (!c) return FW_ERR_NULL;
  int st = check_constants(c, k);
  if (st) return st;
  if (M < 2 || M > 100000)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "M = %zu instants per branch: need 2 to 100000", M);
  if ((st = check_stress_points(c, k->nu, n, x, z, out))) return st;
  fw_cp_constants cp = {youngs_modulus(c, k->nu), k->nu, k->k_findley,
                        k->k_fs, k->sigma_y, k->criteria};
  double *r = malloc(M * sizeof *r), *h = malloc(BLOCK * 8 * M * sizeof *h);
  if (!r || !h) st = fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
  for (size_t j = 0; j < M && !st; j++)
    r[j] = j + 1 == M ? -1.0 : 1.0 - 2.0 * (double)j / (double)(M - 1);
  ctx kx;
  memset(&kx, 0, sizeof kx);
  fw_cycle_bounded *b = NULL;
  double *v = NULL;
  if (!st && !(st = ctx_open(c, &kx))) {
    b = calloc(M, sizeof *b);
    v = malloc(M * (size_t)kx.nt * sizeof *v);
    if (!b || !v) st = fw_error(c->msg, FW_ERR_NOMEM, "out of memory (cycle)");
    for (size_t j = 0; j < M && !st; j++) {
      b[j].v = v + j * (size_t)kx.nt;
      st = ctx_bounded(&kx, r[j], &b[j]);
    }
    for (size_t i0 = 0; i0 < n && !st; i0 += BLOCK) {
      size_t m = n - i0 < BLOCK ? n - i0 : BLOCK;
      st = stress_points(&kx, (int)M, b, r, k->nu, m, x + i0, z + i0, h);
      for (size_t i = 0; i < m && !st; i++) /* both branches: 2 M instants */
        if (fw_critical_plane(h + i * 8 * M, (int)(2 * M), &cp,
                              out + 6 * (i0 + i)))
          st = fw_error(c->msg, FW_ERR_NOMEM, "out of memory (planes)");
    }
  }
  ctx_close(&kx);
  free(b);
  free(v);
  free(r);
  free(h);
  if (!st) c->msg[0] = '\0';
  return st;
}

int fw_fatigue_ruiz(fw_case *c, size_t M, size_t n, const double *x,
                    double *out) {
  if (!c) return FW_ERR_NULL;
  if (M < 2 || M > 100000)
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "M = %zu instants per branch: need 2 to 100000", M);
  double *z = calloc(n + 1, sizeof *z), *s = malloc((8 * M * n + 1) * sizeof *s);
  double *slip = malloc((n + 1) * sizeof *slip);
  int st = (!z || !s || !slip)
               ? fw_error(c->msg, FW_ERR_NOMEM, "out of memory (Ruiz)")
               : check_stress_points(c, 0.0, n, x, z, out);
  if (!st) st = fw_cycle_get_stress_history(c, M, 0.0, n, x, z, s);
  if (!st && c->at_infinity)
    for (size_t i = 0; i < n; i++) slip[i] = 0.0;
  else if (!st)
    st = fw_get_slip(c, n, x, slip);
  for (size_t i = 0; i < n && !st; i++) {
    double smax = 0, qmax = 0;
    for (size_t t = 0; t < 2 * M; t++) {
      const double *o = s + (i * 2 * M + t) * 4;
      smax = fmax(smax, o[0]);
      qmax = fmax(qmax, fabs(o[2])); /* tau_xz(x, 0) = -q */
    }
    out[i] = smax * qmax * fabs(slip[i]);
  }
  free(z);
  free(s);
  free(slip);
  if (!st) c->msg[0] = '\0';
  return st;
}

/* ------------------------------------------------------------ critical distance */

#define LINE_NODES 32

int fw_fatigue_critical_distance(fw_case *c, const fw_fatigue_constants *k,
                                 size_t M, double L, double beta, size_t n,
                                 const double *x, const double *z,
                                 double *out) {
  if (!c) return FW_ERR_NULL;
  if (!(L > 0) || !isfinite(L))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "critical distance L = %g must be finite and > 0", L);
  if (!(beta >= 0 && beta <= 180))
    return fw_error(c->msg, FW_ERR_BAD_ARGUMENT,
                    "direction beta = %g degrees is outside [0, 180]", beta);
  if (n > 0 && (!x || !z || !out))
    return fw_error(c->msg, FW_ERR_NULL, "x, z or out is NULL with n = %zu",
                    n);
  int st = check_constants(c, k);
  if (st) return st;
  gsl_integration_glfixed_table *gl =
      gsl_integration_glfixed_table_alloc(LINE_NODES);
  size_t per = 1 + LINE_NODES; /* the point, then the line's nodes */
  double *px = malloc((n * per + 1) * sizeof *px);
  double *pz = malloc((n * per + 1) * sizeof *pz);
  double *v = malloc((6 * n * per + 1) * sizeof *v), w[LINE_NODES];
  if (!gl || !px || !pz || !v)
    st = fw_error(c->msg, FW_ERR_NOMEM, "out of memory (critical distance)");
  double dx = cos(beta * M_PI / 180), dz = sin(beta * M_PI / 180);
  if (beta == 180) dz = 0; /* along the surface, not an ulp above it */
  if (beta == 0) dz = 0;
  for (size_t i = 0; i < n && !st; i++) {
    double *qx = px + i * per, *qz = pz + i * per;
    qx[0] = x[i] + 0.5 * L * dx;
    qz[0] = z[i] + 0.5 * L * dz;
    for (int j = 0; j < LINE_NODES; j++) {
      double u, wj; /* u in [0, 1], s = 2 L u^2, ds = 4 L u du */
      gsl_integration_glfixed_point(0, 1, (size_t)j, &u, &wj, gl);
      double s = 2 * L * u * u;
      qx[1 + j] = x[i] + s * dx;
      qz[1 + j] = z[i] + s * dz;
      w[j] = wj * 2 * u; /* ds / (2 L) */
    }
  }
  if (!st) st = fw_fatigue_parameters(c, k, M, n * per, px, pz, v);
  for (size_t i = 0; i < n && !st; i++) {
    const double *vi = v + 6 * i * per;
    for (int q = 0; q < 3; q++) {
      if (!(k->criteria & (1u << q))) continue;
      double avg = 0;
      for (int j = 0; j < LINE_NODES; j++) avg += w[j] * vi[6 * (1 + j) + 2 * q];
      out[6 * i + q] = vi[2 * q];
      out[6 * i + 3 + q] = avg;
    }
  }
  if (gl) gsl_integration_glfixed_table_free(gl);
  free(px);
  free(pz);
  free(v);
  return st;
}

int fw_get_singularity_strengths(fw_case *c, double *K_p, double *K_q,
                                 double *K_sigma) {
  if (!c) return FW_ERR_NULL;
  const fw_model *m = &c->model;
  if (K_sigma && !m->has_mu)
    return fw_error(c->msg, FW_ERR_MISSING_PARAM,
                    "K_sigma needs the friction coefficient mu, which this "
                    "case was not given");
  /* (P-bar - Q-bar)/pi in the dimensionless units, times the scales */
  double B = c->disc.no_slip ? 0.0 : (m->P - m->Q) / M_PI;
  if (K_p) *K_p = B * m->Lp * m->Lx;
  if (K_q) *K_q = B * m->Lq * m->Lx;
  if (K_sigma) *K_sigma = 2 * m->mu * B * m->Lp * m->Lx;
  c->msg[0] = '\0';
  return FW_OK;
}
