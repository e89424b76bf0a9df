/*
 * The keys of a case file as the user sees them: section, unit system,
 * unit, default and meaning. One table serves `fretwear run --help`, the
 * JSON echo of the inputs (with their units) and the fix named when a key
 * of the other unit system appears.
 */
#ifndef FRETWEAR_CLI_KEYS_H
#define FRETWEAR_CLI_KEYS_H

#include <stdio.h>

/* Which unit system a key belongs to. */
enum { KEY_DIMLESS = 1, KEY_SI = 2, KEY_BOTH = 3 };

typedef struct {
  const char *section; /* "case", "solver", "profile" or "fatigue" */
  const char *name;
  int systems;         /* KEY_DIMLESS, KEY_SI or KEY_BOTH */
  const char *unit;    /* SI unit, "-" for a pure number, "" for words */
  const char *dflt;    /* default, "" if required or none */
  const char *meaning;
} key_doc;

/* The key of section named name, or NULL. */
const key_doc *key_find(const char *section, const char *name);

/* The unit of a [case] or [solver] key in a case of the given systems
 * (KEY_DIMLESS or KEY_SI): "" if unknown, "-" for dimensionless numbers. */
const char *key_unit(const char *name, int system);

/* Edit distance of a and b (insertions, deletions, substitutions);
 * (size_t)-1 if either has 64 characters or more. */
size_t key_distance(const char *a, const char *b);

/* The key of section nearest to a name it does not know (a typo: at most
 * 2 edits), or NULL; *case_only is 1 when they differ only in case. */
const char *key_nearest(const char *section, const char *name,
                        int *case_only);

/* A typical value of a required [case] key in a case of the given system
 * (KEY_DIMLESS or KEY_SI), for the fix of a missing key: "0.5" for mu;
 * NULL for a key that is not required. */
const char *key_example(const char *name, int system);

/* The key reference of `fretwear run --help`. */
void keys_print_help(FILE *fp);

#endif /* FRETWEAR_CLI_KEYS_H */
