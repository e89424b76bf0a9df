/*
 * The names of the cases in a table: each case file's name without its
 * directory and extension, and for case files of the same name in
 * different directories the shortest end of their paths that tells them
 * apart ("A/case" and "B/case" for A/case.ini and B/case.ini).
 */
#ifndef FRETWEAR_CLI_TABLE_NAMES_H
#define FRETWEAR_CLI_TABLE_NAMES_H

#include <stddef.h>

#include "case_file.h"

/* The names of the n cases cf, as above; NULL if out of memory. Free
 * with table_names_free(names, n). */
char **table_names(const case_file *cf, size_t n);

void table_names_free(char **names, size_t n);

#endif /* FRETWEAR_CLI_TABLE_NAMES_H */
