/*
 * An output path that already holds a file fretwear did not write: an
 * earlier output (told by how fretwear's outputs begin) or an empty file
 * may be replaced, any other file is refused before the command runs.
 */
#ifndef FRETWEAR_CLI_OUTPUT_FOREIGN_H
#define FRETWEAR_CLI_OUTPUT_FOREIGN_H

#include <stddef.h>

/* 0 if path (given as option, e.g. "--out"; NULL or "-": nothing to
 * check) is free to be written as an output, a plot (png) or a text file:
 * missing, empty, or an earlier output of fretwear's of that sort (a plot;
 * a JSON summary, a history CSV, a stress or fatigue table); else -1 with
 * err: "--out notes.txt holds something other than an output of fretwear
 * (its first line: 'important'): give it another name, or remove
 * notes.txt first". */
int output_foreign(const char *option, const char *path, int png, char *err,
                   size_t errlen);

#endif /* FRETWEAR_CLI_OUTPUT_FOREIGN_H */
