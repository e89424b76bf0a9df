/*
 * A single bad point of a profile table file (table_spike.h).
 */
#include "table_spike.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sort_doubles.h"
#include "table_length.h"

/* The median of the m <= 5 values v (m odd). */
static double median_of(const double *v, size_t m) {
  double s[5];
  size_t i, j;
  for (i = 0; i < m; i++) {
    double t = v[i];
    for (j = i; j > 0 && s[j - 1] > t; j--)
      s[j] = s[j - 1];
    s[j] = t;
  }
  return s[m / 2];
}

/* How many points either side of inner point k of n are around it: 2,
 * or 1 next to an end. */
static size_t half_around(size_t n, size_t k) {
  return k == 1 || k + 2 == n ? 1 : 2;
}

/* The median f of the points around inner point k, k among them. */
static double median_around(const double *f, size_t n, size_t k) {
  size_t h = half_around(n, k);
  return median_of(f + k - h, 2 * h + 1);
}

/* The stand-off 90 % of the inner points of f stay within; -1 if out of
 * memory (the noise test is then left out). */
static double trace_noise(const double *f, size_t n) {
  double *d = malloc((n - 2) * sizeof *d), q;
  if (d == NULL)
    return -1.0;
  for (size_t k = 1; k + 1 < n; k++)
    d[k - 1] = fabs(f[k] - median_around(f, n, k));
  sort_doubles(d, n - 2);
  q = d[(size_t)(0.9 * (double)(n - 3))];
  free(d);
  return q;
}

void table_spike_find(const double *x, const double *f, const double *lines,
                      size_t n, table_spike *s) {
  size_t k, hi = 0, lo = 0, hi2, lo2;
  double worst = 0;
  s->line = 0;
  s->more = 0;
  if (n < 4)
    return;
  /* the highest and lowest f and the next ones: the range without k */
  for (k = 1; k < n; k++) {
    if (f[k] > f[hi])
      hi = k;
    if (f[k] < f[lo])
      lo = k;
  }
  hi2 = hi == 0 ? 1 : 0;
  lo2 = lo == 0 ? 1 : 0;
  for (k = 0; k < n; k++) {
    if (k != hi && f[k] > f[hi2])
      hi2 = k;
    if (k != lo && f[k] < f[lo2])
      lo2 = k;
  }
  s->noise = n >= SPIKE_TRACE_POINTS ? trace_noise(f, n) : 0.0;
  for (k = 1; k + 1 < n; k++) {
    size_t h = half_around(n, k);
    double med = median_around(f, n, k);
    double rise = f[k == hi ? hi2 : hi] - f[k == lo ? lo2 : lo];
    double off = fabs(f[k] - med), ratio = off / rise;
    int spike = ratio > SPIKE_OVER_RISE ||
                (s->noise >= 0 && n >= SPIKE_TRACE_POINTS &&
                 off > SPIKE_OVER_NOISE * s->noise &&
                 ratio > SPIKE_MIN_RISE);
    if (!(rise > 0) || !spike)
      continue;
    if (s->line > 0)
      s->more++;
    if (ratio > worst) {
      worst = ratio;
      s->line = (int)lines[k];
      s->x = x[k];
      s->f = f[k];
      s->median = med;
      s->first = (int)lines[k - h];
      s->last = (int)lines[k + h];
      s->rise = rise;
    }
  }
}

void table_spike_words(const table_spike *s, const char *file, int si,
                       double x_scale, double f_scale, char *buf,
                       size_t cap) {
  char x[64], f[64], off[64], med[64], rise[64], more[160] = "";
  double d = s->f - s->median;
  table_length(si, s->x * x_scale, x_scale, 6, x, sizeof x);
  table_length(si, s->f * f_scale, f_scale, 6, f, sizeof f);
  table_length(si, fabs(d) * f_scale, f_scale, 4, off, sizeof off);
  table_length(si, s->median * f_scale, f_scale, 6, med, sizeof med);
  table_length(si, s->rise * f_scale, f_scale, 4, rise, sizeof rise);
  if (s->more > 0)
    snprintf(more, sizeof more, " (and %zu other point%s of the table "
             "stand%s off so)", s->more,
             s->more == 1 ? "" : "s", s->more == 1 ? "s" : "");
  char noise[160] = "", nz[64];
  if (s->noise > 0) {
    table_length(si, s->noise * f_scale, f_scale, 3, nz, sizeof nz);
    double times = fabs(d) / s->noise; /* 1002, not 1e+03 */
    snprintf(noise, sizeof noise, ", and %.*g times the trace's noise (%s: "
             "9 of 10 of its points stand off less)", times < 1e3 ? 3 : 6,
             times < 1e3 ? times : round(times), nz);
  }
  snprintf(buf, cap, "[profile] table = %.200s, line %d: the point x = %s, "
           "f = %s stands %s %s the median of the points around it (lines "
           "%d to %d), f = %s: %.3g times the table's rise without it "
           "(%s, from its lowest f to its highest)%s%s. A single bad point "
           "changes the contact and the wear, and smooth and monotone do "
           "not remove it: check that line of the file, and if it is no "
           "measurement, delete it or make it a comment (# at its start)",
           file, s->line, x, f, off, d < 0 ? "below" : "above", s->first,
           s->last, med, fabs(d) / s->rise, rise, noise, more);
}
