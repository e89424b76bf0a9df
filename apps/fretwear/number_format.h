/*
 * Numbers in the CLI's CSV and JSON outputs: at full precision, as short
 * as reads back exactly.
 */
#ifndef FRETWEAR_CLI_NUMBER_FORMAT_H
#define FRETWEAR_CLI_NUMBER_FORMAT_H

#include <stddef.h>

/* The shorter of %.15g and %.17g that reads back as v (cap >= 32); -0
 * is written 0. */
void number_format(char *buf, size_t cap, double v);

/* A cycle count as the CLI's messages write it: "1e6" for 1000000, "200",
 * "15e3", "12345", a fraction in three digits with a plain exponent ("8.06e5", "2.24e4");
 * "inf". */
void number_format_cycles(char *buf, size_t cap, double N);

#endif /* FRETWEAR_CLI_NUMBER_FORMAT_H */
