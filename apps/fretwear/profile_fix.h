/*
 * Measured traces made into profile tables ([profile] symmetrize and
 * monotone): a trace across the whole pad folded about its middle, and a
 * noisy f made non-decreasing from the centre outwards.
 */
#ifndef FRETWEAR_CLI_PROFILE_FIX_H
#define FRETWEAR_CLI_PROFILE_FIX_H

#include "profile_input.h"

/* symmetrize = yes: x must increase; the trace is folded about the middle
 * of its x range, xc = (x_first + x_last) / 2, and the two halves are
 * averaged: the new points are r = 0 and r = x_k - xc of the points right
 * of xc, with f(r) = (f(xc - r) + f(xc + r)) / 2, both halves interpolated
 * linearly. lines follows (the line of the right-hand point; r = 0: the
 * line of the point nearest xc). Returns 0, -2 out of memory, or k + 1 > 0
 * when point k + 1 (counted from 1) has an x not above the one before. */
long profile_symmetrize(number_list *x, number_list *f, number_list *lines);

/* monotone = yes: f replaced by its least-squares non-decreasing fit (the
 * isotonic regression, by pooling adjacent violators: each run of points
 * that decreases gets the mean of its f). Returns the largest change. */
double profile_monotone(number_list *f);

#endif /* FRETWEAR_CLI_PROFILE_FIX_H */
