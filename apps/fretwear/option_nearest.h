/*
 * The option or command a mistyped one was meant to be: `--jsn` is
 * --json, `runn` is run.
 */
#ifndef FRETWEAR_CLI_OPTION_NEAREST_H
#define FRETWEAR_CLI_OPTION_NEAREST_H

#include <stdio.h>

/* The one of names (a NULL-terminated list) within 2 edits of arg (its
 * part before '='), the nearest; else the one name that arg, 3 characters
 * or more, begins (--hist: --history); NULL if none is. */
const char *option_nearest(const char *arg, const char *const *names);

/* "fretwear[ cmd]: unknown option ARG (did you mean --OPT?)" to fp; the
 * options a NULL-terminated list; the hint is left out when none is within
 * 2 edits of ARG (its part before '='). */
void option_unknown(FILE *fp, const char *cmd, const char *arg,
                    const char *const *options);

#endif /* FRETWEAR_CLI_OPTION_NEAREST_H */
