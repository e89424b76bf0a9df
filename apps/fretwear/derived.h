/*
 * The dimensionless set (6.1) a case reduces to, for the JSON summary: for
 * an SI case the scalings of the library (docs/internals.md, correction 3), for a
 * dimensionless case its own keys; and Q* / (mu P) for both.
 */
#ifndef FRETWEAR_CLI_DERIVED_H
#define FRETWEAR_CLI_DERIVED_H

#include <stddef.h>

#include "case_file.h"

#define DERIVED_MAX 8

typedef struct {
  const char *name[DERIVED_MAX];
  double value[DERIVED_MAX];
  size_t n;
} derived_set;

/* The derived set of cf's inputs (those that are given). */
void derived_compute(const case_file *cf, derived_set *out);

#endif /* FRETWEAR_CLI_DERIVED_H */
