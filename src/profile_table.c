/* A tabulated profile f(x), x >= 0 (measured data): the points are checked,
 * f(0) is subtracted, and the even extension of the points (-x_k, f_k),
 * (x_k, f_k) is interpolated by Steffen's monotone cubic
 * (monotone_cubic.c, as GSL's gsl_interp_steffen): on monotone data it is monotone, C1, and exact for
 * the constant and the linear parts of the data, so a flat base stays flat
 * and f' >= 0 for x >= 0; as the spline of the even profile it has
 * f'(0) = 0 (Steffen's one-sided end slope would not). Beyond the last
 * point f continues
 * linearly with the end slope (only root brackets look there; a case needs
 * the table to reach its mesh, case_create.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fw_profile.h"

struct fw_table {
  size_t n;
  double *x, *f;   /* f - f(0) */
  double *ex, *ef; /* the even extension, 2n - 1 points ... */
  double *ep;      /* ... and its cubic's slopes there */
  double flat;     /* largest knot with f = 0 */
};

void fw_table_free(fw_table *t) {
  if (!t) return;
  free(t->ep);
  free(t->x);
  free(t->f);
  free(t->ex);
  free(t->ef);
  free(t);
}

static int build(size_t n, const double *x, const double *f, double f0,
                 fw_table **out, char *msg) {
  fw_table *t = calloc(1, sizeof *t);
  size_t ne = 2 * n - 1;
  if (t) {
    t->n = n;
    t->x = malloc(n * sizeof *t->x);
    t->f = malloc(n * sizeof *t->f);
    t->ex = malloc(ne * sizeof *t->ex);
    t->ef = malloc(ne * sizeof *t->ef);
    t->ep = malloc(ne * sizeof *t->ep);
  }
  if (!t || !t->x || !t->f || !t->ex || !t->ef || !t->ep) {
    fw_table_free(t);
    return fw_error(msg, FW_ERR_NOMEM, "out of memory (profile table, %zu "
                    "points)", n);
  }
  for (size_t k = 0; k < n; k++) {
    t->x[k] = x[k];
    t->f[k] = f[k] - f0;
    if (t->f[k] == 0.0) t->flat = x[k];
  }
  for (size_t k = 0; k < n; k++) {
    t->ex[n - 1 - k] = -t->x[k];
    t->ex[n - 1 + k] = t->x[k];
    t->ef[n - 1 - k] = t->ef[n - 1 + k] = t->f[k];
  }
  t->ex[n - 1] = 0.0; /* not -0 */
  fw_cubic_slopes(ne, t->ex, t->ef, t->ep);
  *out = t;
  return FW_OK;
}

/* Points are named as the user counts them, from 1 (point k + 1 is x[k]). */
int fw_table_create(size_t n, const double *x, const double *f,
                    fw_table **out, char *msg) {
  if (!x || !f)
    return fw_error(msg, FW_ERR_NULL, "profile table: the array of %s is "
                    "NULL", !x ? "x" : "f");
  if (n < FW_TABLE_MIN)
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "profile table: %zu points, at least %d are needed", n,
                    FW_TABLE_MIN);
  for (size_t k = 0; k < n; k++)
    if (!isfinite(x[k]) || !isfinite(f[k]))
      return fw_error(msg, FW_ERR_BAD_PARAM,
                      "profile table: point %zu (x = %g, f = %g) is not "
                      "finite", k + 1, x[k], f[k]);
  if (x[0] != 0.0)
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "profile table: point 1 has x = %.15g; the table must "
                    "start at the centre, x = 0 (the profile is symmetric)",
                    x[0]);
  for (size_t k = 1; k < n; k++) {
    if (!(x[k] > x[k - 1]))
      return fw_error(msg, FW_ERR_BAD_PARAM,
                      "profile table: point %zu has x = %.15g, not above "
                      "x = %.15g of point %zu (x must increase from point "
                      "to point)", k + 1, x[k], x[k - 1], k);
    if (!(f[k] >= f[k - 1]))
      return fw_error(msg, FW_ERR_BAD_PARAM,
                      "profile table: point %zu has f = %.15g, below "
                      "f = %.15g of point %zu (f must not decrease from the "
                      "centre outwards)", k + 1, f[k], f[k - 1], k);
  }
  if (!(f[n - 1] > f[0]))
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "profile table: f is constant (%.15g): a flat punch "
                    "with sharp edges has no bounded contact", f[0]);
  return build(n, x, f, f[0], out, msg);
}

int fw_table_copy(const fw_table *t, fw_table **out, char *msg) {
  return build(t->n, t->x, t->f, 0.0, out, msg);
}

void fw_table_eval(const fw_table *t, double x, double *f, double *fp) {
  double xe = t->x[t->n - 1];
  size_t ne = 2 * t->n - 1;
  if (x >= xe) { /* the cubic's slope at the last knot */
    double s = t->ep[ne - 1];
    *f = t->f[t->n - 1] + s * (x - xe);
    *fp = s;
    return;
  }
  if (x < 0) x = 0;
  fw_cubic_eval(ne, t->ex, t->ef, t->ep, x, f, fp);
}

size_t fw_table_size(const fw_table *t) { return t->n; }
const double *fw_table_x(const fw_table *t) { return t->x; }
double fw_table_end(const fw_table *t) { return t->x[t->n - 1]; }
double fw_table_flat(const fw_table *t) { return t->flat; }
