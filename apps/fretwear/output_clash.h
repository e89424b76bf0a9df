/*
 * Two outputs of one run that would be the same file (or would overwrite
 * the case file): found before the run from the resolved paths, the
 * profile CSV names from the report list.
 */
#ifndef FRETWEAR_CLI_OUTPUT_CLASH_H
#define FRETWEAR_CLI_OUTPUT_CLASH_H

#include <stddef.h>

#include "case_file.h"

/* 0 if the case file case_path, --json json, --history history (NULL:
 * not asked for; "-": standard output) and the profile CSVs in csv_dir
 * (NULL: none) are all different files; else -1 with both named in err:
 * "--json a.json and --history a.json are the same file". */
int output_clash(const case_file *cf, const char *case_path,
                 const char *json, const char *history, const char *csv_dir,
                 char *err, size_t errlen);

#endif /* FRETWEAR_CLI_OUTPUT_CLASH_H */
