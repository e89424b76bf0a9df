/*
 * An output path that already holds a file fretwear did not write there:
 * an earlier output of the same kind (told by how fretwear's outputs
 * begin) or an empty file may be replaced, any other file (also another
 * kind of fretwear output) is refused before the command runs.
 */
#ifndef FRETWEAR_CLI_OUTPUT_FOREIGN_H
#define FRETWEAR_CLI_OUTPUT_FOREIGN_H

#include <stddef.h>

/* The kinds of output, each replacing only its own. */
typedef enum {
  FOREIGN_JSON,    /* run --json */
  FOREIGN_HISTORY, /* run --history */
  FOREIGN_CYCLE,   /* stress, fatigue --out: a stress or fatigue table */
  FOREIGN_PLOT,    /* plot: a PNG image */
  FOREIGN_PROFILE  /* run --csv-dir: a profile CSV */
} foreign_kind;

/* 0 if path (given as option, e.g. "--out"; NULL or "-": nothing to
 * check) is free to be written as an output of kind: missing, empty, or
 * an earlier output of that kind (not a directory); else -1 with err:
 * "--history out is a directory: ...", "--out h.csv holds a
 * fretwear history CSV, not a stress or fatigue table: give it another
 * name, or remove h.csv first". */
int output_foreign(const char *option, const char *path, foreign_kind kind,
                   char *err, size_t errlen);

#endif /* FRETWEAR_CLI_OUTPUT_FOREIGN_H */
