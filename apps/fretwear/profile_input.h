/*
 * Tabulated profiles for case files: the points (x, f) of a [profile]
 * section, from a text file of columns (table = FILE) or from inline lists (x = ...,
 * f = ..., continued on indented lines), in the case's length unit.
 */
#ifndef FRETWEAR_CLI_PROFILE_INPUT_H
#define FRETWEAR_CLI_PROFILE_INPUT_H

#include <stddef.h>
#include <stdio.h>

/* A growing list of numbers. */
typedef struct {
  double *v;
  size_t n, cap;
} number_list;

/* Append the comma-separated numbers of text (a trailing comma is allowed:
 * the list continues on the next line); 0, or -1 with the reason in err
 * ("entry 'abc': not a number"). */
int number_list_append(number_list *l, const char *text, char *err,
                       size_t errlen);

/* Read the points of a text file, one a line, into x and f: columns
 * col_x and col_f (counted from 1) of fields separated by a comma (blanks
 * around it allowed), or by blanks or tabs; max_cols > 0: a line of more
 * columns is refused (0: the other columns are not read); '#' starts a
 * comment line;
 * blank lines (and lines of empty cells only, as a spreadsheet's ",,,")
 * and the lines before the first point that do not start with
 * a number (headers) are skipped; a line that does not start with a
 * number after the first point is refused (make it a comment, or delete
 * it), as is a file of decimal commas with a cell of a decimal point (or
 * the other way round). lines gets the file line of each point. 0, or -1
 * with "FILE, line L: reason" in err ("FILE: not a text file" for a
 * binary file). */
int profile_file_read(const char *path, int col_x, int col_f, int max_cols,
                      number_list *x, number_list *f, number_list *lines,
                      char *err, size_t errlen);

/* The lines after a table's last point that are no points (statistics
 * an instrument writes below its data). */
typedef struct {
  int first, last; /* their first and last line (0: none) */
  char text[64];   /* the first of them (cut, a tab written <tab>) */
} table_footer;

/* profile_file_read for a [profile] table: lines after the last point
 * that do not start with a number are skipped too, and said in footer
 * (a non-point line among the points is refused, with the fix). */
int profile_table_read(const char *path, int col_x, int col_f,
                       number_list *x, number_list *f, number_list *lines,
                       table_footer *footer, char *err, size_t errlen);

/* Whether line has nothing but blanks, commas and semicolons: no cell
 * with anything in it (a spreadsheet writes ",,," below its data). */
int line_is_blank(const char *line);

void number_list_free(number_list *l);

/* Whether the open file has a NUL byte in its first kilobytes: not a text
 * file. The file is rewound. */
int file_looks_binary(FILE *fp);

#endif /* FRETWEAR_CLI_PROFILE_INPUT_H */
