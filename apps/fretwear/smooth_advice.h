/*
 * The cutoff of the Gaussian filter of a measured trace (smooth = CUTOFF)
 * that the messages propose. Two rules bound it: at least
 * SMOOTH_SPACING_MIN times the spacing of the points (a shorter one
 * filters little of their noise) and at most SMOOTH_SLIP times the slip
 * zone's width a(0) - c* (a wider one changes the contact, and draws a
 * warning). When the points are too far apart for the slip zone no cutoff
 * meets both, and the messages say so with what to do instead.
 */
#ifndef FRETWEAR_CLI_SMOOTH_ADVICE_H
#define FRETWEAR_CLI_SMOOTH_ADVICE_H

#include <stddef.h>

#define SMOOTH_SPACING_MIN 10.0
#define SMOOTH_SPACING_MAX 30.0
#define SMOOTH_SLIP 3.0

/* The advice for points spacing apart and a slip zone slip wide (NaN: not
 * known yet), both in the unit of smooth, whose name (with a leading
 * blank: " mm") is unit: "filter the trace with smooth = CUTOFF ..." with
 * a cutoff within both rules, or why there is none and what to do. */
void smooth_advice(double spacing, double slip, const char *unit,
                   char *text, size_t cap);

/* Whether no cutoff meets both rules; then text gets why and what to do
 * ("no cutoff is both ...: give a finer trace ... or smooth the trace in
 * the profilometer's software"). */
int smooth_impossible(double spacing, double slip, const char *unit,
                      char *text, size_t cap);

#endif /* FRETWEAR_CLI_SMOOTH_ADVICE_H */
