/*
 * Tabulated profiles for case files: the points (x, f) of a [profile]
 * section, from a CSV file (table = FILE) or from inline lists (x = ...,
 * f = ..., continued on indented lines), in the case's length unit.
 */
#ifndef FRETWEAR_CLI_PROFILE_INPUT_H
#define FRETWEAR_CLI_PROFILE_INPUT_H

#include <stddef.h>

/* A growing list of numbers. */
typedef struct {
  double *v;
  size_t n, cap;
} number_list;

/* Append the comma-separated numbers of text (a trailing comma is allowed:
 * the list continues on the next line); 0, or -1 with the reason in err
 * ("entry 'abc': not a number"). */
int number_list_append(number_list *l, const char *text, char *err,
                       size_t errlen);

/* Read a CSV file of two columns x,f (one point a line; '#' starts a
 * comment line; blank lines and one header line before the first point are
 * skipped) into x and f. 0, or -1 with "FILE:LINE: reason" in err. */
int profile_csv_read(const char *path, number_list *x, number_list *f,
                     char *err, size_t errlen);

void number_list_free(number_list *l);

#endif /* FRETWEAR_CLI_PROFILE_INPUT_H */
