/* A general symmetric profile f(x) = f1 + f2 (section 1): a table
 * (profile_table.c) or the caller's function, evaluated in the scaled
 * units of a case, F(X) = f(L X)/L^2, F'(X) = f'(L X)/L, and the one
 * quadrature the general path uses (stick_general.c, asymptotic_general.c).
 *
 * Quadrature, and why it cannot abort the host: GSL's qag/qags/qawc report
 * a failure through the error handler, which aborts by default, and the
 * library does not change that process-wide handler. So
 *   - tables: between two knots the spline is one cubic, so every
 *     integrand here is smooth on the panels between the knots (mapped to
 *     the integration variable) and the node of a divided difference; a
 *     fixed Gauss-Legendre rule of 2 to 8 points on each panel (by its
 *     width and distance to the nearest pole: glq; gsl_integration_glfixed,
 *     a plain weighted sum) has no failure mode, and its error is at
 *     rounding level (tests: test_stick_general, test_asymptotic_general);
 *   - functions: GSL's doubly adaptive cquad, whose only handler calls are
 *     for invalid arguments (never passed: fixed tolerances, a workspace,
 *     finite limits); divergence is a return code, checked, and the error
 *     estimate is checked against the target.
 * A failure of the caller's function is recorded where it happens (the
 * integrators then see 0, never NaN) and reported by fw_gprofile_status. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "fw_profile.h"

#define GL_ORDER 8 /* highest order; 2 is exact for cubics */
#define CQUAD_INTERVALS 200
#define QUAD_REL 1e-11  /* cquad targets, scaled units (integrals O(1)) */
#define QUAD_ABS 1e-13
#define QUAD_ACCEPT 1e-8 /* larger cquad error estimates are refused */

enum { FAIL_NONE, FAIL_RC, FAIL_NONFINITE, FAIL_SLOPE };

/* cquad's workspace, allocated here: gsl_integration_cquad_workspace_alloc
 * reports a failed allocation through GSL's error handler, which aborts by
 * default. */
static gsl_integration_cquad_workspace *cquad_alloc(size_t n) {
  gsl_integration_cquad_workspace *w = malloc(sizeof *w);
  if (!w) return NULL;
  w->size = n;
  w->ivals = malloc(n * sizeof *w->ivals);
  w->heap = malloc(n * sizeof *w->heap);
  if (!w->ivals || !w->heap) {
    free(w->ivals);
    free(w->heap);
    free(w);
    return NULL;
  }
  return w;
}

static void cquad_free(gsl_integration_cquad_workspace *w) {
  if (!w) return;
  free(w->ivals);
  free(w->heap);
  free(w);
}

void fw_gprofile_free(fw_gprofile *gp) {
  if (!gp) return;
  fw_table_free(gp->table);
  cquad_free(gp->cq);
  for (int q = 2; q <= GL_ORDER; q++)
    if (gp->gl[q]) gsl_integration_glfixed_table_free(gp->gl[q]);
  free(gp);
}

/* A profile with its workspace: the cquad workspace for a function, the
 * Gauss-Legendre tables for a table (GSL's precomputed ones for these
 * orders: static, nothing is allocated). */
static int with_workspace(fw_gprofile *gp, fw_gprofile **out, char *msg) {
  gp->L = 1.0;
  int ok = 1;
  if (gp->table)
    for (int q = 2; q <= GL_ORDER; q++)
      ok = ok && (gp->gl[q] = gsl_integration_glfixed_table_alloc(q));
  else
    ok = (gp->cq = cquad_alloc(CQUAD_INTERVALS)) != NULL;
  if (!ok) {
    fw_gprofile_free(gp);
    return fw_error(msg, FW_ERR_NOMEM, "out of memory (profile quadrature)");
  }
  *out = gp;
  return FW_OK;
}

int fw_gprofile_table(size_t n, const double *x, const double *f,
                      fw_gprofile **out, char *msg) {
  fw_gprofile *gp = calloc(1, sizeof *gp);
  if (!gp) return fw_error(msg, FW_ERR_NOMEM, "out of memory (profile)");
  int st = fw_table_create(n, x, f, &gp->table, msg);
  if (st) {
    free(gp);
    return st;
  }
  return with_workspace(gp, out, msg);
}

int fw_gprofile_function(fw_profile_fn fn, void *user, fw_gprofile **out,
                         char *msg) {
  if (!fn) return fw_error(msg, FW_ERR_NULL, "profile function is NULL");
  fw_gprofile *gp = calloc(1, sizeof *gp);
  if (!gp) return fw_error(msg, FW_ERR_NOMEM, "out of memory (profile)");
  gp->fn = fn;
  gp->user = user;
  return with_workspace(gp, out, msg);
}

int fw_gprofile_copy(const fw_gprofile *src, fw_gprofile **out, char *msg) {
  fw_gprofile *gp = calloc(1, sizeof *gp);
  if (!gp) return fw_error(msg, FW_ERR_NOMEM, "out of memory (profile)");
  gp->fn = src->fn;
  gp->user = src->user;
  if (src->table) {
    int st = fw_table_copy(src->table, &gp->table, msg);
    if (st) {
      free(gp);
      return st;
    }
  }
  return with_workspace(gp, out, msg);
}

/* f, f' of the caller's function at x >= 0, recorded if bad. */
static void call_fn(fw_gprofile *gp, double x, double *f, double *fp) {
  int rc = gp->fn(x, gp->user, f, fp);
  int bad = rc ? FAIL_RC
               : !isfinite(*f) || !isfinite(*fp) ? FAIL_NONFINITE
               : *fp < 0 ? FAIL_SLOPE : FAIL_NONE;
  if (!bad) return;
  if (!gp->fail) {
    gp->fail = bad;
    gp->fail_rc = rc;
    gp->fail_x = x;
    gp->fail_f = *f;
    gp->fail_fp = *fp;
  }
  *f = *fp = 0.0;
}

int fw_gprofile_prepare(fw_gprofile *gp, double L, char *msg) {
  gp->L = L;
  gp->f0 = 0.0;
  if (gp->fn) {
    double fp;
    call_fn(gp, 0.0, &gp->f0, &fp);
  }
  return fw_gprofile_status(gp, msg);
}

void fw_gprofile_eval(fw_gprofile *gp, double X, double *F, double *Fp) {
  double x = fabs(X) * gp->L, f, fp;
  gp->evals++;
  if (gp->table)
    fw_table_eval(gp->table, x, &f, &fp);
  else
    call_fn(gp, x, &f, &fp);
  if (gp->fail) f = fp = 0.0;
  *F = (gp->fn ? f - gp->f0 : f) / (gp->L * gp->L);
  *Fp = (X < 0 ? -fp : fp) / gp->L;
}

int fw_gprofile_status(const fw_gprofile *gp, char *msg) {
  switch (gp->fail) {
  case FAIL_RC:
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "profile function returned %d at x = %.17g", gp->fail_rc,
                    gp->fail_x);
  case FAIL_NONFINITE:
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "profile function at x = %.17g gave f = %g, f' = %g: "
                    "not finite", gp->fail_x, gp->fail_f, gp->fail_fp);
  case FAIL_SLOPE:
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "profile function at x = %.17g gave f' = %.17g < 0: the "
                    "profile must be non-decreasing for x >= 0", gp->fail_x,
                    gp->fail_fp);
  default: return FW_OK;
  }
}

double fw_gprofile_end(const fw_gprofile *gp) {
  return gp->table ? fw_table_end(gp->table) / gp->L : HUGE_VAL;
}

/* A function's flat part [0, X] (f = f(0) there; f is non-decreasing) by
 * bisection on f(X) = f(0) up to upper, to rounding. */
double fw_gprofile_flat(fw_gprofile *gp, double upper) {
  if (gp->table) return fw_table_flat(gp->table) / gp->L;
  double lo = 0.0, hi = upper, F, Fp;
  fw_gprofile_eval(gp, hi, &F, &Fp);
  if (F == 0.0) return hi;
  for (int k = 0; k < 64 && hi - lo > 2 * DBL_EPSILON * hi; k++) {
    double m = 0.5 * (lo + hi);
    fw_gprofile_eval(gp, m, &F, &Fp);
    if (F == 0.0) lo = m; else hi = m;
  }
  return lo;
}

/* The integration variable of a point t (scaled length). */
static double var_of(double t, double c) {
  return c > 0 ? asin(fmax(-1.0, fmin(1.0, t / c))) : t;
}

/* Gauss-Legendre on [u0, u1] at distance D from the nearest pole (or
 * from nothing: D = HUGE_VAL), with the lowest order q <= GL_ORDER whose
 * error bound rho^(-2q) is below 1e-16, rho = z + sqrt(z^2 - 1),
 * z = 1 + 2 min(D, 1)/w: the integrands vary on a scale 1 in the scaled
 * units away from poles, so a dense table's short panels need only 2 to 4
 * points. */
static double glq(fw_gprofile *gp, gsl_function *G, double u0, double u1,
                  double D) {
  double w = u1 - u0, z = 1 + 2 * fmin(D, 1.0) / w;
  double q = ceil(16 * M_LN10 / (2 * log(z + sqrt((z - 1) * (z + 1)))));
  int order = q < 2 ? 2 : q > GL_ORDER ? GL_ORDER : (int)q;
  return gsl_integration_glfixed(G, u0, u1, gp->gl[order]);
}

/* Gauss-Legendre on [u0, u1], graded towards the node cut of a divided
 * difference when the panel lies on another cubic than x: the integrand
 * then has a pole at cut (of size the jump of f'' times the distance to the
 * knot squared), and an 8-point rule on a piece of width w at distance D
 * from a pole errs by about rho^-16, rho = z + sqrt(z^2 - 1), z = 1 + 2D/w:
 * pieces of width D/2 (z = 5) keep that below 1e-16. At most GRADE_MAX
 * pieces (widths over 1.5^80 = 1e14): nearer than that the pole's size,
 * ~ D^2, is below rounding. */
#define GRADE_MAX 80
static double gl_graded(fw_gprofile *gp, gsl_function *G, double u0,
                        double u1, double cut) {
  double sum = 0.0;
  if (cut < u0) {
    for (int k = 0; k < GRADE_MAX && u1 - u0 > 0.5 * (u0 - cut); k++) {
      double u = u0 + 0.5 * (u0 - cut);
      sum += glq(gp, G, u0, u, u0 - cut);
      u0 = u;
    }
    return sum + glq(gp, G, u0, u1, u0 - cut);
  }
  for (int k = 0; k < GRADE_MAX && u1 - u0 > 0.5 * (cut - u1); k++) {
    double u = u1 - 0.5 * (cut - u1);
    sum += glq(gp, G, u, u1, cut - u1);
    u1 = u;
  }
  return sum + glq(gp, G, u0, u1, cut - u1);
}

/* The poles a panel [u0, u1] is graded towards: the node cut of a divided
 * difference, and lo - edge, hi + edge when the integrand varies on a scale
 * edge at the ends (edge = 0: no such scale); the nearest one counts. */
typedef struct { double lo, hi, cut, edge; } poles;

static double nearest_pole(const poles *q, double u0, double u1) {
  double best = q->cut, dist = q->cut < u0 ? u0 - q->cut : q->cut - u1;
  if (q->edge > 0) {
    if (u0 - (q->lo - q->edge) < dist) {
      best = q->lo - q->edge;
      dist = u0 - best;
    }
    if ((q->hi + q->edge) - u1 < dist) best = q->hi + q->edge;
  }
  return best;
}

/* The panel [*u0, u1] (if it lies in (lo, hi) and ascends), then *u0 = u1.
 * A panel shorter than PANEL_MIN of the range (a knot an ulp from the node
 * of a divided difference) is skipped: its share is of that order, and its
 * nodes would meet the 0/0 of the divided difference. The two panels at
 * the cut lie on x's own cubic: no pole there. */
#define PANEL_MIN 1e-12
static void panel(fw_gprofile *gp, gsl_function *G, const poles *q, double u1,
                  double *u0, double *sum) {
  if (!(u1 > *u0 && u1 <= q->hi && u1 > q->lo)) return;
  if (u1 - *u0 > PANEL_MIN * (q->hi - q->lo)) {
    double pole = nearest_pole(q, *u0, u1);
    *sum += pole == *u0 || pole == u1 ? glq(gp, G, *u0, u1, HUGE_VAL)
                                      : gl_graded(gp, G, *u0, u1, pole);
  }
  *u0 = u1;
}

/* Panels of a table between lo and hi: the knots +-x_k and tx, in the
 * integration variable, visited in ascending order. */
static double gl_panels(fw_gprofile *gp, gsl_function *G, double c,
                        double lo, double hi, double tx, double edge) {
  const double *xk = fw_table_x(gp->table);
  size_t n = fw_table_size(gp->table);
  poles q = {lo, hi, isfinite(tx) ? var_of(tx, c) : HUGE_VAL, edge};
  double sum = 0.0, u0 = lo;
  /* knots of the even extension ascending: -x_{n-1} .. -x_1, x_0 .. x_{n-1} */
  for (size_t i = 0; i < 2 * n; i++) {
    double xs = i < n ? -xk[n - 1 - i] : xk[i - n];
    double u = var_of(xs / gp->L, c);
    if (q.cut < u) panel(gp, G, &q, q.cut, &u0, &sum);
    panel(gp, G, &q, u, &u0, &sum);
  }
  panel(gp, G, &q, q.cut, &u0, &sum);
  panel(gp, G, &q, hi, &u0, &sum);
  return sum;
}

int fw_gprofile_integrate(fw_gprofile *gp, double (*g)(double, void *),
                          void *par, double c, double lo, double hi,
                          double tx, double edge, double *result,
                          const char *what, char *msg) {
  gsl_function G = {g, par};
  if (gp->table) {
    *result = gl_panels(gp, &G, c, lo, hi, tx, edge);
  } else {
    double cut = isfinite(tx) ? var_of(tx, c) : lo, r1 = 0, e1 = 0;
    double r2 = 0, e2 = 0;
    int st = GSL_SUCCESS;
    if (cut > lo && cut < hi)
      st = gsl_integration_cquad(&G, lo, cut, QUAD_ABS, QUAD_REL, gp->cq,
                                 &r1, &e1, NULL);
    else
      cut = lo;
    if (st == GSL_SUCCESS)
      st = gsl_integration_cquad(&G, cut, hi, QUAD_ABS, QUAD_REL, gp->cq,
                                 &r2, &e2, NULL);
    *result = r1 + r2;
    int bad = fw_gprofile_status(gp, msg);
    if (bad) return bad;
    if (st != GSL_SUCCESS || !(e1 + e2 <= QUAD_ACCEPT * fmax(1.0, fabs(*result))))
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "%s: quadrature of the profile function did not reach "
                      "%.0e (estimate %.3g, %s)", what, QUAD_ACCEPT, e1 + e2,
                      gsl_strerror(st));
  }
  if (!isfinite(*result))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE, "%s: quadrature gave %g",
                    what, *result);
  return fw_gprofile_status(gp, msg);
}
