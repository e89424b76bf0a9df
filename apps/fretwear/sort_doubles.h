/*
 * Numbers sorted in increasing order (qsort with the one comparison the
 * CLI needs).
 */
#ifndef FRETWEAR_CLI_SORT_DOUBLES_H
#define FRETWEAR_CLI_SORT_DOUBLES_H

#include <stddef.h>

/* Sort the n values v in increasing order (no NaN among them). */
void sort_doubles(double *v, size_t n);

#endif /* FRETWEAR_CLI_SORT_DOUBLES_H */
