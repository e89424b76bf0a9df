/* Bracketed root finding for the scalar equations of the method (the
 * half-width equations (7.2), a_inf from (5.7)): GSL's Brent solver, kept
 * away from GSL's error handler (which aborts by default, and which a
 * library may not switch off for its host): entered only with a verified
 * bracket of finite values of opposite sign, its memory allocated here
 * (gsl_root_fsolver_alloc reports a failed allocation through the
 * handler), and the equation guarded so that the solver never sees a
 * non-finite value (its iteration reports those through the handler too):
 * one stops the search and is reported. */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "fw_base.h"

typedef struct {
  double (*f)(double, void *);
  void *par;
  int bad;
  double x_bad;
} guarded;

/* f, or 0 (a root, which ends the search) where f is not finite. */
static double guard(double x, void *p) {
  guarded *g = p;
  double v = g->f(x, g->par);
  if (isfinite(v)) return v;
  if (!g->bad) g->x_bad = x;
  g->bad = 1;
  return 0.0;
}

int fw_root_bracketed(double (*f)(double, void *), void *par, double lo,
                      double hi, double *root, const char *what, char *msg) {
  double flo = f(lo, par), fhi = f(hi, par);
  if (!isfinite(flo) || !isfinite(fhi) || (flo < 0 && fhi < 0) ||
      (flo > 0 && fhi > 0) || !(lo <= hi))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                    "%s: no bracket of the root in [%.6g, %.6g]", what, lo, hi);
  guarded g = {f, par, 0, 0};
  gsl_function F = {guard, &g};
  gsl_root_fsolver s = {gsl_root_fsolver_brent, NULL, 0, 0, 0, NULL};
  if (!(s.state = malloc(s.type->size)))
    return fw_error(msg, FW_ERR_NOMEM, "%s: out of memory", what);
  int status = gsl_root_fsolver_set(&s, &F, lo, hi);
  for (int it = 0; status == GSL_SUCCESS && !g.bad && it < 200; it++) {
    status = gsl_root_fsolver_iterate(&s);
    if (gsl_root_test_interval(s.x_lower, s.x_upper, 0.0,
                               4 * GSL_DBL_EPSILON) == GSL_SUCCESS)
      break;
  }
  *root = s.root;
  free(s.state);
  if (g.bad)
    return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                    "%s: the equation is not finite at %.17g", what, g.x_bad);
  if (status != GSL_SUCCESS || !isfinite(*root))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE, "%s: %s", what,
                    gsl_strerror(status));
  return FW_OK;
}
