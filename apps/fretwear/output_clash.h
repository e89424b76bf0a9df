/*
 * Two outputs of one command that would be the same file, or an output
 * that would overwrite one of its inputs (the case file, the case's
 * [profile] table, --points): found before the run from the resolved
 * paths, the profile CSV names from the report list.
 */
#ifndef FRETWEAR_CLI_OUTPUT_CLASH_H
#define FRETWEAR_CLI_OUTPUT_CLASH_H

#include <stddef.h>

#include "case_file.h"

/* The files a command writes; NULL: not asked for, "-": standard output. */
typedef struct {
  const char *json;    /* run --json */
  const char *history; /* run --history */
  const char *csv_dir; /* run --csv-dir: the profile CSVs in it */
  const char *out;     /* stress, fatigue --out */
} clash_outputs;

/* 0 if the outputs o are all different files and none of them is the
 * case file case_path, its [profile] table file or points (--points;
 * NULL: none); else -1 with both named in err: "the case file a.ini and
 * --out a.ini are the same file: give them different names". */
int output_clash(const case_file *cf, const char *case_path,
                 const char *points, const clash_outputs *o, char *err,
                 size_t errlen);

#endif /* FRETWEAR_CLI_OUTPUT_CLASH_H */
