/*
 * Measured traces made into profile tables (profile_fix.h).
 */
#include "profile_fix.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>

/* The reach of the filter's weights, in cutoffs: beyond it they are below
 * exp(-pi (1.5 / alpha)^2) = 1e-14 of the centre's. */
#define SMOOTH_REACH 1.5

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

static void reverse(number_list *l) {
  for (size_t i = 0, j = l->n; i + 1 < j; i++, j--) {
    double t = l->v[i];
    l->v[i] = l->v[j - 1];
    l->v[j - 1] = t;
  }
}

long profile_reverse_falling(number_list *x, number_list *f,
                             number_list *lines) {
  size_t n = x->n, k;
  if (n < 2 || !(x->v[1] < x->v[0])) return 0;
  for (k = 2; k < n; k++)
    if (!(x->v[k] < x->v[k - 1])) return (long)k + 1;
  reverse(x);
  reverse(f);
  if (lines->n == n) reverse(lines);
  return 1;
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

double profile_end_rise(const number_list *x, const number_list *f,
                        double *mid) {
  size_t n = x->n;
  double hi, lo;
  *mid = interp(x->v, f->v, n, 0.5 * (x->v[0] + x->v[n - 1]));
  hi = fmax(f->v[0], f->v[n - 1]) - *mid;
  lo = fmin(f->v[0], f->v[n - 1]) - *mid;
  return hi > 0 ? lo / hi : 1.0;
}

int profile_looks_full(const number_list *x, const number_list *f,
                       size_t *lowest) {
  size_t n = f->n, lo = 0, k;
  double hi = -HUGE_VAL;
  if (n < 5)
    return 0;
  for (k = 0; k < n; k++) {
    if (f->v[k] < f->v[lo]) lo = k;
    if (f->v[k] > hi) hi = f->v[k];
  }
  double span = x->v[n - 1] - x->v[0], range = hi - f->v[lo];
  double at = (x->v[lo] - x->v[0]) / span;
  *lowest = lo;
  return range > 0 && at > 0.05 && at < 0.95 &&
         f->v[0] - f->v[lo] > 0.25 * range &&
         f->v[n - 1] - f->v[lo] > 0.25 * range;
}

int profile_smooth(const number_list *x, number_list *f, double cutoff) {
  size_t n = x->n, lo = 0, i, j;
  double s = sqrt(log(2.0) / M_PI) * cutoff, reach = SMOOTH_REACH * cutoff;
  /* the points within reach of one point, its mirror images included */
  double *px = malloc(2 * n * sizeof *px), *pf = malloc(2 * n * sizeof *pf);
  double *pw = malloc(2 * n * sizeof *pw), *out = malloc(n * sizeof *out);
  int rc = 0;
  if (px == NULL || pf == NULL || pw == NULL || out == NULL)
    rc = -2;
  for (i = 0; rc == 0 && i < n; i++) {
    size_t m = 0, near = 0;
    double c0, c1, c00, c01, c11, chisq;
    while (x->v[lo] < x->v[i] - reach)
      lo++;
    for (j = 0; j < n && x->v[j] + x->v[i] <= reach; j++)
      if (x->v[j] > 0) { /* (-x_j, f_j) of the even profile */
        px[m] = -x->v[j];
        pf[m] = f->v[j];
        pw[m++] = exp(-M_PI * pow((x->v[j] + x->v[i]) / s, 2));
      }
    for (j = lo; j < n && x->v[j] <= x->v[i] + reach; j++) {
      double t = x->v[j] - x->v[i];
      px[m] = x->v[j];
      pf[m] = f->v[j];
      pw[m++] = exp(-M_PI * (t / s) * (t / s));
      near += fabs(t) <= cutoff;
    }
    if (near < 3) {
      rc = -1;
      break;
    }
    gsl_fit_wlinear(px, 1, pw, 1, pf, 1, m, &c0, &c1, &c00, &c01, &c11,
                    &chisq);
    out[i] = c0 + c1 * x->v[i];
  }
  for (i = 0; rc == 0 && i < n; i++)
    f->v[i] = out[i];
  free(px);
  free(pf);
  free(pw);
  free(out);
  return rc;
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
