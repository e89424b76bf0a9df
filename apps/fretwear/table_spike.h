/*
 * A single bad point of a profile table file (a spike of the instrument, a
 * mistyped value): a point whose f stands off the median of the points
 * around it by more than half the table's rise, warned of before the run.
 */
#ifndef FRETWEAR_CLI_TABLE_SPIKE_H
#define FRETWEAR_CLI_TABLE_SPIKE_H

#include <stddef.h>

/* The share of the table's rise (the range of f of its other points) by
 * which a point's f may stand off the median of the 5 points around it
 * (3 next to an end): measured, 0.027 at most on the noisy traces of the
 * tests, 0 on every table without noise, the coarse ones of steep edges
 * too (a median of points that rise, or fall, in turn is the middle one),
 * 0.33 at the lowest point of the coarsest trace across a pad
 * (table_short.tsv, 6 points); 1.57 for one point of 50 um in the flat of
 * a trace rising 27 um, which made W(1e6) 31 % low. */
#define SPIKE_OVER_RISE 0.5

/* In a measured trace (at least SPIKE_TRACE_POINTS points) a point is also
 * a spike when it stands off by more than SPIKE_OVER_NOISE times the
 * trace's noise (the stand-off that 90 % of its points stay within) and by
 * more than SPIKE_MIN_RISE of its rise: measured, the largest stand-off of
 * the tests' and examples' traces of 50 points or more is 2.9 times their
 * noise where they have noise, and 0.0051 of the rise where they have
 * none (the bottom of a trace across a pad); one point 5 um high
 * on a trace of 1000 points rising 56 um with 5 nm noise (0.089 of the
 * rise, over 100 times the noise) made W(1e6) 14 % low. */
#define SPIKE_TRACE_POINTS 50
#define SPIKE_OVER_NOISE 20.0
#define SPIKE_MIN_RISE 0.02

/* The table's point that stands farthest off, if a spike (else line is
 * 0). In the file's units. */
typedef struct {
  int line;              /* its line in the file (0: none) */
  double x, f;           /* its x and f */
  double median;         /* the median f of the points around it */
  int first, last;       /* the lines of those points */
  double rise;           /* the range of f of the other points */
  double noise;          /* the trace's noise (0: not a measured trace) */
  size_t more;           /* other spikes */
} table_spike;

/* The spike of the n points x, f (as read) at file lines lines, into s. */
void table_spike_find(const double *x, const double *f, const double *lines,
                      size_t n, table_spike *s);

/* The warning on s, into buf: "[profile] table = FILE, line L: the point
 * x = ..., f = ... stands ... above the median ...: check that line ...";
 * lengths in the file's units (x_scale, f_scale: their factors to m) and
 * in m (si), or in R. */
void table_spike_words(const table_spike *s, const char *file, int si,
                       double x_scale, double f_scale, char *buf,
                       size_t cap);

#endif /* FRETWEAR_CLI_TABLE_SPIKE_H */
