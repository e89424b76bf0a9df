/* The fields of a state on the fixed mesh (fw_disc.h): storage, the nodes
 * and values a state's piecewise-linear functions live on, the wear volume,
 * the wear rate, and Newton's first guess from two states. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fw_disc.h"

/* The arrays of a state, in one list for alloc, free and copy. */
#define FIELD_ARRAYS(x) {&(x)->p, &(x)->w, &(x)->s}
#define N_FIELD_ARRAYS 3

int fw_fields_alloc(fw_fields *f, int M) {
  memset(f, 0, sizeof *f);
  double **arr[N_FIELD_ARRAYS] = FIELD_ARRAYS(f);
  for (int k = 0; k < N_FIELD_ARRAYS; k++)
    if (!(*arr[k] = calloc((size_t)M + 1, sizeof **arr[k])))
      return FW_ERR_NOMEM;
  return FW_OK;
}

void fw_fields_free(fw_fields *f) {
  double **arr[N_FIELD_ARRAYS] = FIELD_ARRAYS(f);
  for (int k = 0; k < N_FIELD_ARRAYS; k++) {
    free(*arr[k]);
    *arr[k] = NULL;
  }
}

void fw_fields_copy(fw_fields *dst, const fw_fields *src, int M) {
  fw_fields keep = *dst;
  *dst = *src;
  double **d[N_FIELD_ARRAYS] = FIELD_ARRAYS(dst);
  double **k[N_FIELD_ARRAYS] = FIELD_ARRAYS(&keep);
  double **sr[N_FIELD_ARRAYS] = FIELD_ARRAYS((fw_fields *)src);
  for (int j = 0; j < N_FIELD_ARRAYS; j++) {
    *d[j] = *k[j];
    memcpy(*d[j], *sr[j], ((size_t)M + 1) * sizeof **d[j]);
  }
}

double fw_disc_b(const fw_disc *d, double a) {
  double r = (a - 1.0) / (FW_EDGE_RAMP * d->edge);
  double s = r <= 0 ? 0 : r >= 1 ? 1 : r * r * (3.0 - 2.0 * r);
  return a - (d->edge0 + (d->edge - d->edge0) * s);
}

void fw_fields_nodes(const fw_disc *d, const fw_fields *f, double *t) {
  memcpy(t, d->mesh.X, (size_t)f->m * sizeof *t);
  t[f->m] = fw_disc_b(d, f->a);
  t[f->m + 1] = f->a;
}

void fw_fields_values(const fw_fields *f, const double *fixed, double vb,
                      double v_edge, double *v) {
  memcpy(v, fixed, (size_t)f->m * sizeof *v);
  v[f->m] = vb;
  v[f->m + 1] = v_edge;
}

double fw_fields_volume(const fw_disc *d, const double *v, double a) {
  const double *X = d->mesh.X;
  double W = 0;
  for (int k = d->mesh.ic; k < d->mesh.M && X[k] < a; k++) {
    double x1 = fmin(X[k + 1], a);
    double v1 = v[k] + (v[k + 1] - v[k]) * (x1 - X[k]) / (X[k + 1] - X[k]);
    W += 0.5 * (v[k] + v1) * (x1 - X[k]);
  }
  return W;
}

double fw_fields_interp(int n, const double *t, const double *v, double x) {
  double ax = fabs(x);
  if (ax >= t[n - 1]) return ax == t[n - 1] ? v[n - 1] : 0.0;
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (t[mid] <= ax) lo = mid; else hi = mid;
  }
  return v[lo] + (v[hi] - v[lo]) * (ax - t[lo]) / (t[hi] - t[lo]);
}

double fw_fields_rate(const fw_disc *d, const fw_fields *f, int i) {
  return 2.0 * d->Kw * fabs(f->s[i]) * f->p[i];
}

double fw_fields_node_width(const fw_disc *d, int i) {
  const double *X = d->mesh.X;
  int M = d->mesh.M;
  return 0.5 * ((i < M ? X[i + 1] : X[i]) - (i > 0 ? X[i - 1] : X[i]));
}

/* As implicit integrators predict; the pressure of f_prev is known at
 * every fixed node inside its contact (passive nodes included, contact.c). */
void fw_fields_predict(const fw_disc *d, const fw_fields *f,
                       const fw_fields *f_prev, double r, fw_fields *guess) {
  const double *X = d->mesh.X;
  double a = f->a + r * (f->a - f_prev->a);
  if (!(fw_disc_b(d, a) > X[f->m - 1]) || !(a < X[d->mesh.M])) return;
  guess->a = a;
  for (int i = 0; i < f->m; i++)
    guess->p[i] = f->p[i] + r * (f->p[i] - f_prev->p[i]);
  guess->pb = f->pb + r * (f->pb - f_prev->pb);
}
