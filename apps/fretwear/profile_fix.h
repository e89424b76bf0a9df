/*
 * Measured traces made into profile tables ([profile] symmetrize, smooth
 * and monotone): a trace across the whole pad folded about its middle (and
 * told when it is given without symmetrize), its noise filtered out, and
 * f made non-decreasing from the centre outwards.
 */
#ifndef FRETWEAR_CLI_PROFILE_FIX_H
#define FRETWEAR_CLI_PROFILE_FIX_H

#include "profile_input.h"

/* A trace whose x falls from its first point to its second (a
 * profilometer tracing right to left): if x falls from each point to the
 * next, the points are put in reverse order (x, f and lines, if it has
 * as many entries), and 1 is returned; if some point k + 1 (counted from
 * 1) has an x not below the one before, k + 1 (> 1); a trace whose x
 * does not fall at its start: 0, nothing done. */
long profile_reverse_falling(number_list *x, number_list *f,
                             number_list *lines);

/* symmetrize = yes: x must increase; the trace is folded about the middle
 * of its x range, xc = (x_first + x_last) / 2, and the two halves are
 * averaged: the new points are r = 0 and r = x_k - xc of the points right
 * of xc, with f(r) = (f(xc - r) + f(xc + r)) / 2, both halves interpolated
 * linearly. lines follows (the line of the right-hand point; r = 0: the
 * line of the point nearest xc). Returns 0, -2 out of memory, or k + 1 > 0
 * when point k + 1 (counted from 1) has an x not above the one before. */
long profile_symmetrize(number_list *x, number_list *f, number_list *lines);

/* How far the lower end of the trace x, f (x increasing, at least 2
 * points) rises above the middle of its x range, as a fraction of the
 * higher end's rise (1 if neither end is above the middle): near 1 for a
 * trace across the whole pad, near 0 (or below) for one that stops inside
 * the pad. *mid gets f at the middle. */
double profile_end_rise(const number_list *x, const number_list *f,
                        double *mid);

/* Whether the trace x, f (x increasing) looks like one across the whole
 * pad: f falls from its first point to a minimum inside the x range (not
 * in its first or last 5 %) and rises again, both ends more than a quarter of f's range
 * above that minimum (a trace from the centre starts at its minimum, up to
 * the noise). *lowest gets the index of the minimum. */
int profile_looks_full(const number_list *x, const number_list *f,
                       size_t *lowest);

/* smooth = cutoff: f replaced by the Gaussian regression filter of the
 * trace (ISO 16610-21's weights s(t) = exp(-pi (t / (alpha cutoff))^2),
 * alpha = sqrt(ln 2 / pi), which pass half the amplitude of a wavelength
 * equal to the cutoff), as a local straight-line fit: at each point the
 * weighted least-squares line through the points within 1.5 cutoff
 * (GSL gsl_fit_wlinear), so that the ends keep their slope; the points
 * at x < 0 of the even profile, (-x, f), take part near the centre. A
 * parabola f = x^2 / (2 R) comes out higher by cutoff^2 alpha^2 /
 * (4 pi R), the same at every x (removed with f(0)) except within about
 * a cutoff of the end of a flat part and of the last point. Returns 0, -2 out of memory, or -1
 * if some point has fewer than 3 points within a cutoff (the cutoff is too
 * short for the spacing of the points). */
int profile_smooth(const number_list *x, number_list *f, double cutoff);

/* monotone = yes: f replaced by its least-squares non-decreasing fit (the
 * isotonic regression, by pooling adjacent violators: each run of points
 * that decreases gets the mean of its f). Returns the largest change. */
double profile_monotone(number_list *f);

#endif /* FRETWEAR_CLI_PROFILE_FIX_H */
