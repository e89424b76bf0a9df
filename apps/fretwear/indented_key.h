/*
 * Keys written indented. inih reads a line that starts with a blank, after
 * a key of the same section, as a continuation of that key's value (the
 * way report and [profile] x and f go on over several lines); a
 * continuation that is itself "key = value" (or inih's "key: value") is a
 * key line written indented, as many INI files are.
 */
#ifndef FRETWEAR_CLI_INDENTED_KEY_H
#define FRETWEAR_CLI_INDENTED_KEY_H

#include <stddef.h>

/* If line (a continuation as inih hands it over, trimmed) is "key = value"
 * or "key: value" with key a name (letters, digits, '_', not starting
 * with a digit), key into key (cap bytes) and 1, with *value at its value
 * (blanks skipped); else 0. */
int indented_key_split(const char *line, char *key, size_t cap,
                       const char **value);

/* A continuation line without the inline comment inih cuts off other
 * lines but leaves on continuations (from a ';' after a blank on) and the
 * blanks before it: copied into buf (cap bytes) and returned; line itself
 * if it does not fit. */
const char *indented_uncomment(const char *line, char *buf, size_t cap);

#endif /* FRETWEAR_CLI_INDENTED_KEY_H */
