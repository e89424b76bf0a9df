/*
 * Numbers in the CLI's CSV and JSON outputs: at full precision, as short
 * as reads back exactly.
 */
#ifndef FRETWEAR_CLI_NUMBER_FORMAT_H
#define FRETWEAR_CLI_NUMBER_FORMAT_H

#include <stddef.h>

/* The shorter of %.15g and %.17g that reads back as v (cap >= 32). */
void number_format(char *buf, size_t cap, double v);

#endif /* FRETWEAR_CLI_NUMBER_FORMAT_H */
