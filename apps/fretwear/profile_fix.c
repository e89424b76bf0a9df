/*
 * Measured traces made into profile tables (profile_fix.h).
 */
#include "profile_fix.h"

#include <math.h>
#include <stdlib.h>

/* f at xq by linear interpolation of the ascending x (x[0] <= xq <=
 * x[n-1]). */
static double interp(const double *x, const double *f, size_t n, double xq) {
  size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (x[mid] <= xq) lo = mid;
    else hi = mid;
  }
  if (hi == lo) return f[lo];
  double t = (xq - x[lo]) / (x[hi] - x[lo]);
  return f[lo] + t * (f[hi] - f[lo]);
}

long profile_symmetrize(number_list *x, number_list *f, number_list *lines) {
  size_t n = x->n, m = 0, k, near = 0;
  if (n < 2) return 0;
  for (k = 1; k < n; k++)
    if (!(x->v[k] > x->v[k - 1])) return (long)k + 1;
  double xc = 0.5 * (x->v[0] + x->v[n - 1]);
  double *nx = malloc(n * sizeof *nx), *nf = malloc(n * sizeof *nf);
  double *nl = malloc(n * sizeof *nl);
  if (nx == NULL || nf == NULL || nl == NULL) {
    free(nx);
    free(nf);
    free(nl);
    return -2;
  }
  for (k = 1; k < n; k++)
    if (fabs(x->v[k] - xc) < fabs(x->v[near] - xc)) near = k;
  nx[m] = 0.0;
  nf[m] = interp(x->v, f->v, n, xc);
  nl[m++] = lines->n == n ? lines->v[near] : 0.0;
  for (k = 0; k < n; k++) {
    double r = x->v[k] - xc;
    if (!(r > 0)) continue;
    if (k == n - 1) r = x->v[n - 1] - xc; /* xc - r is x[0] exactly */
    nx[m] = r;
    nf[m] = 0.5 * (interp(x->v, f->v, n, xc - r) + f->v[k]);
    nl[m++] = lines->n == n ? lines->v[k] : 0.0;
  }
  free(x->v);
  free(f->v);
  x->v = nx;
  f->v = nf;
  x->n = f->n = m;
  x->cap = f->cap = n;
  if (lines->n == n) {
    free(lines->v);
    lines->v = nl;
    lines->n = m;
    lines->cap = n;
  } else {
    free(nl);
  }
  return 0;
}

double profile_monotone(number_list *f) {
  size_t n = f->n, nb = 0, k;
  double change = 0.0;
  /* blocks: mean value and count, merged while they decrease */
  double *mean = malloc(n * sizeof *mean);
  size_t *count = malloc(n * sizeof *count);
  if (n == 0 || mean == NULL || count == NULL) {
    free(mean);
    free(count);
    return n == 0 ? 0.0 : NAN;
  }
  for (k = 0; k < n; k++) {
    mean[nb] = f->v[k];
    count[nb++] = 1;
    while (nb > 1 && mean[nb - 2] > mean[nb - 1]) {
      size_t c = count[nb - 2] + count[nb - 1];
      mean[nb - 2] = (mean[nb - 2] * (double)count[nb - 2] +
                      mean[nb - 1] * (double)count[nb - 1]) / (double)c;
      count[nb - 2] = c;
      nb--;
    }
  }
  for (size_t b = 0, i = 0; b < nb; b++)
    for (size_t j = 0; j < count[b]; j++, i++) {
      if (fabs(mean[b] - f->v[i]) > change) change = fabs(mean[b] - f->v[i]);
      f->v[i] = mean[b];
    }
  free(mean);
  free(count);
  return change;
}
