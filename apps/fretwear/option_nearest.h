/*
 * The option a mistyped one was meant to be: `--jsn` is --json.
 */
#ifndef FRETWEAR_CLI_OPTION_NEAREST_H
#define FRETWEAR_CLI_OPTION_NEAREST_H

#include <stdio.h>

/* "fretwear[ cmd]: unknown option ARG (did you mean --OPT?)" to fp; the
 * options a NULL-terminated list; the hint is left out when none is within
 * 2 edits of ARG (its part before '='). */
void option_unknown(FILE *fp, const char *cmd, const char *arg,
                    const char *const *options);

#endif /* FRETWEAR_CLI_OPTION_NEAREST_H */
