/* Bracketed root finding for the scalar equations of the method (the
 * half-width equations (7.2), a_inf from (5.7)): GSL's Brent solver, entered
 * only with a verified bracket of finite values of opposite sign, so that
 * GSL's error handler (which aborts by default) is never reached for
 * accepted inputs. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "fw_base.h"

int fw_root_bracketed(double (*f)(double, void *), void *par, double lo,
                      double hi, double *root, const char *what, char *msg) {
  double flo = f(lo, par), fhi = f(hi, par);
  if (!isfinite(flo) || !isfinite(fhi) || (flo < 0 && fhi < 0) ||
      (flo > 0 && fhi > 0))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                    "%s: no bracket of the root in [%.6g, %.6g]", what, lo, hi);
  gsl_function F = {f, par};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return fw_error(msg, FW_ERR_NOMEM, "%s: out of memory", what);
  int status = gsl_root_fsolver_set(s, &F, lo, hi);
  for (int it = 0; status == GSL_SUCCESS && it < 200; it++) {
    status = gsl_root_fsolver_iterate(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                               gsl_root_fsolver_x_upper(s), 0.0,
                               4 * GSL_DBL_EPSILON) == GSL_SUCCESS)
      break;
  }
  *root = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  if (status != GSL_SUCCESS || !isfinite(*root))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE, "%s: %s", what,
                    gsl_strerror(status));
  return FW_OK;
}
