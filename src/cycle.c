/* The tractions over one load cycle at fixed N, for identical elastic
 * bodies (Ciavarella; Jaeger): p does not change over the cycle, and on
 * unloading from Q* to Q = r Q*
 *   q(x, Q) = q(x, Q*) - 2 mu (p - p'),
 * where p' is the pressure-like distribution that solves the contact
 * equation (6.2) with the current (worn) gap on |x| < c' and is bounded at
 * +-c' (p'(c') = 0), its half-width c' fixed by its load
 *   int p' = P - (Q* - Q) / (2 mu).
 * Reloading from -Q* mirrors it: q_reload(x, r) = -q_unload(x, -r).
 * At r = 1, p' = p (c' = a); at r = -1, p' = p_c* (c' = c*: the gap inside
 * c* is unworn), so q(-Q*) = -q(Q*).
 *
 * The discrete p' is the discretisation (6.6) of the case restricted to
 * [0, c']: linear on the state's nodes below c' and c' itself, collocated
 * at those nodes, the row at c' subtracted (the rigid approach), so that at
 * c' = a it is the case's own linear system and p' = p. A node closer to
 * c' than DROP of its element is left out (its value interpolated), so no
 * element degenerates (as the active node set of contact.c). The load of p' rises steeply with c' just outside
 * c* on a worn state (the wear grows like sqrt(x - c*) there): c' is
 * bracketed from c* outwards with geometrically growing steps, then found
 * by Brent's method. p_c* (exact, nodal) and the discrete p' at c* differ
 * by the discretisation error of p_c*: between the load of p_c* and that of
 * the discrete p' at c1 (c* if that carries more than p_c*, else the c'
 * where it carries as much more as it fell short at c*), p' is the
 * load-weighted blend of p_c* and p'(c1), so the branch ends are exact, the
 * branch continuous and the loads hold on the whole branch. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fw_cycle.h"

#define DROP 1e-3 /* the element next to c' no shorter than this of the one
                     before it: its divided differences in the kernel rows
                     lose digits like 1/DROP (a load noise of up to 6e-9
                     of P at this value; larger values cost accuracy) */
#define FIRST_STEP 1e-7 /* first bracket step, of a - c* */

struct fw_cycle_work {
  int nt;
  double *G;    /* g(t_i, t_l), nt x nt */
  double *u, *g, *row, *A, *b, *v;
  int *ipiv;
  /* the root finder's problem */
  const fw_cycle_input *in;
  double target;
  int status;
  char *msg;
};

int fw_cycle_work_create(const fw_cycle_input *in, fw_cycle_work **out) {
  int n = in->nt;
  fw_cycle_work *w = calloc(1, sizeof *w);
  *out = w;
  if (!w) return FW_ERR_NOMEM;
  w->nt = n;
  size_t n2 = (size_t)n * (size_t)n, n1 = (size_t)n + 1;
  w->G = malloc(n2 * sizeof *w->G);
  w->A = malloc(n2 * sizeof *w->A);
  double **vec[] = {&w->u, &w->g, &w->row, &w->b, &w->v};
  for (size_t i = 0; i < sizeof vec / sizeof *vec; i++)
    *vec[i] = malloc(n1 * sizeof **vec[i]);
  w->ipiv = malloc(n1 * sizeof *w->ipiv);
  if (!w->G || !w->A || !w->u || !w->g || !w->row || !w->b || !w->v ||
      !w->ipiv) {
    fw_cycle_work_free(w);
    *out = NULL;
    return FW_ERR_NOMEM;
  }
  for (int i = 0; i < n; i++)
    for (int l = 0; l < n; l++)
      w->G[(size_t)i * n + l] = fw_kernel_g(in->t[i], in->t[l]);
  return FW_OK;
}

void fw_cycle_work_free(fw_cycle_work *w) {
  if (!w) return;
  free(w->G);
  free(w->A);
  free(w->u);
  free(w->g);
  free(w->row);
  free(w->b);
  free(w->v);
  free(w->ipiv);
  free(w);
}

static double gap(const fw_cycle_input *in, double x) {
  return in->f(fabs(x), in->user) + fw_fields_interp(in->nt, in->t, in->e, x);
}

double fw_cycle_bounded_load(const fw_cycle_input *in,
                             const fw_cycle_bounded *b) {
  double L = 0;
  for (int j = 0; j < b->k; j++) {
    double t1 = j + 1 < b->k ? in->t[j + 1] : b->c;
    double v1 = j + 1 < b->k ? b->v[j + 1] : 0.0;
    L += (b->v[j] + v1) * (t1 - in->t[j]);
  }
  return L; /* 2 x the trapezoids over [0, c] */
}

/* The discrete bounded p' of half-width c into b (c* <= c <= a). */
static int bounded_at(const fw_cycle_input *in, fw_cycle_work *w, double c,
                      fw_cycle_bounded *b, char *msg) {
  const double *t = in->t;
  int k = 0;
  while (k < in->nt && t[k] < c) k++; /* t[0..k-1] < c */
  int n = k; /* unknowns: the kept nodes */
  if (n >= 2 && c - t[n - 1] < DROP * (t[n - 1] - t[n - 2])) n--;
  memcpy(w->u, t, (size_t)n * sizeof *w->u);
  w->u[n] = c;
  for (int l = 0; l <= n; l++) w->g[l] = fw_kernel_g(c, w->u[l]);
  for (int j = 0; j < n; j++) w->row[j] = fw_kernel_log_entry(j, w->u, w->g, c);
  double Gc = gap(in, c);
  for (int i = 0; i < n; i++) {
    const double *Gi = w->G + (size_t)i * in->nt;
    memcpy(w->g, Gi, (size_t)n * sizeof *w->g);
    w->g[n] = fw_kernel_g(t[i], c);
    for (int j = 0; j < n; j++)
      w->A[i + (size_t)j * n] = fw_kernel_log_entry(j, w->u, w->g, t[i]) - w->row[j];
    w->b[i] = in->f(t[i], in->user) + in->e[i] - Gc;
  }
  int one = 1, info = 0;
  dgesv_(&n, &one, w->A, &n, w->ipiv, w->b, &n, &info);
  if (info != 0)
    return fw_error(msg, FW_ERR_SINGULAR,
                    "bounded solution of half-width %.6g: dgesv info = %d",
                    c, info);
  b->c = c;
  b->k = k;
  memcpy(b->v, w->b, (size_t)n * sizeof *b->v);
  if (n < k) /* the node left out, on the element [u_{n-1}, c] */
    b->v[n] = w->b[n - 1] * (c - t[n]) / (c - t[n - 1]);
  return FW_OK;
}

static double load_residual(double c, void *par) {
  fw_cycle_work *w = par;
  fw_cycle_bounded b = {0, 0, w->v};
  if (w->status) return 0.0;
  w->status = bounded_at(w->in, w, c, &b, w->msg);
  return w->status ? 0.0 : fw_cycle_bounded_load(w->in, &b) - w->target;
}

/* out = the exact p (r = 1) or p_c* (r = -1) */
static void exact_end(const fw_cycle_input *in, const double *v, int k,
                      fw_cycle_bounded *out) {
  out->k = k;
  out->c = in->t[k];
  memcpy(out->v, v, (size_t)k * sizeof *out->v);
}

/* The discrete p' whose load is target (> the load at c*): c' bracketed
 * from c* outwards with geometrically growing steps, then Brent. */
static int solve_load(const fw_cycle_input *in, fw_cycle_work *w,
                      double target, fw_cycle_bounded *out, char *msg) {
  double cs = in->t[in->ic], a = in->t[in->nt - 1];
  w->in = in;
  w->target = target;
  w->status = FW_OK;
  w->msg = msg;
  double lo = cs, hi = cs, step = FIRST_STEP * (a - cs), f_hi;
  do {
    lo = hi;
    hi = fmin(cs + step, a);
    step *= 2;
    f_hi = load_residual(hi, w);
    if (w->status) return w->status;
  } while (f_hi < 0 && hi < a);
  double c = hi;
  if (f_hi > 0) {
    int st = fw_root_bracketed(load_residual, w, lo, hi, &c,
                               "half-width c' of the cycle", msg);
    if (w->status) return w->status;
    if (st) return st;
  }
  return bounded_at(in, w, c, out, msg);
}

int fw_cycle_bounded_solve(const fw_cycle_input *in, fw_cycle_work *w,
                           double r, fw_cycle_bounded *out, char *msg) {
  int ic = in->ic, na = in->nt - 1;
  if (!(r >= -1 && r <= 1))
    return fw_error(msg, FW_ERR_BAD_ARGUMENT,
                    "Q/Q* = %.17g is outside [-1, 1]", r);
  if (r == 1 || in->Qs == 0) {
    exact_end(in, in->p, na, out);
    return FW_OK;
  }
  if (r == -1) {
    exact_end(in, in->ps, ic, out);
    return FW_OK;
  }
  double Lps = in->P - in->Qs, T = in->P - 0.5 * in->Qs * (1 - r);
  /* the end of the blend: c* if the discrete p' there carries more than
   * p_c*, else where it carries as much more as it fell short at c* */
  int st = bounded_at(in, w, in->t[ic], out, msg);
  if (st) return st;
  double L1 = fw_cycle_bounded_load(in, out);
  if (L1 <= Lps) {
    if ((st = solve_load(in, w, 2 * Lps - L1, out, msg))) return st;
    L1 = fw_cycle_bounded_load(in, out);
  }
  if (T > L1) return solve_load(in, w, T, out, msg);
  double s = L1 > Lps ? (T - Lps) / (L1 - Lps) : 0.0; /* p_c* .. p'(c1) */
  for (int j = 0; j < out->k; j++)
    out->v[j] = (j < ic ? in->ps[j] : 0.0) +
                s * (out->v[j] - (j < ic ? in->ps[j] : 0.0));
  return FW_OK;
}

double fw_cycle_shear_at(const fw_cycle_input *in, const fw_cycle_bounded *b,
                         double x) {
  int n = in->nt;
  double pv = 0.0, ax = fabs(x);
  if (ax < b->c) {
    int k = 0;
    while (k + 1 < b->k && in->t[k + 1] <= ax) k++;
    double t1 = k + 1 < b->k ? in->t[k + 1] : b->c;
    double v1 = k + 1 < b->k ? b->v[k + 1] : 0.0;
    pv = b->v[k] + (v1 - b->v[k]) * (ax - in->t[k]) / (t1 - in->t[k]);
  }
  return fw_fields_interp(n, in->t, in->qs, x) -
         2.0 * (fw_fields_interp(n, in->t, in->p, x) - pv);
}
