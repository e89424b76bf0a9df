/*
 * `fretwear init si|dimensionless`: a commented template case file that
 * runs as it is.
 */
#ifndef FRETWEAR_CLI_INIT_H
#define FRETWEAR_CLI_INIT_H

/* The template of units "si" or "dimensionless" (case-insensitive), or
 * NULL for any other name. */
const char *init_template(const char *units);

#endif /* FRETWEAR_CLI_INIT_H */
