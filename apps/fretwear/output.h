/*
 * Output files that appear only when complete: each is written to a
 * temporary file in its own directory, made when the file is opened (with
 * any missing directory of its path, so a path that cannot be written is
 * found before a run starts), and renamed
 * to its name once it is complete; a file given up on is removed. "-" is
 * standard output.
 */
#ifndef FRETWEAR_CLI_OUTPUT_H
#define FRETWEAR_CLI_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
  const char *path; /* the final name; "-": standard output */
  char tmp[4096];   /* the temporary file ("" for standard output) */
  FILE *fp;         /* NULL while closed */
} out_file;

/* Create the temporary file of path (and the missing directories of its
 * path). 0, or -1 with "PATH: reason" in err. */
int out_open(out_file *o, const char *path, char *err, size_t errlen);

/* Close, check for write errors and rename to the final name. 0, or -1
 * with the reason in err (the temporary file is then removed). */
int out_commit(out_file *o, char *err, size_t errlen);

/* Give the temporary file tmp (made 0600 by mkstemp) the usual
 * permissions (0666 less the umask) and rename it to path; 0 or -1. */
int out_rename(const char *tmp, const char *path);

/* Remove the temporary file (nothing if closed or standard output). */
void out_abort(out_file *o);

/* Remove every temporary file still open, from a signal handler (only
 * unlink: async-signal-safe). */
void out_remove_pending(void);

/* Remove the directories this process made (out_make_parents,
 * out_make_dir) that are empty, the deepest first: a refused, failed or
 * stopped run leaves none behind. Only rmdir: async-signal-safe. Also run
 * at exit, once a directory was made. */
void out_remove_made_dirs(void);

/* The missing directories of path, every level before its last '/' (as
 * mkdir -p of its directory). 0, or -1 with "PATH: reason" in err. */
int out_make_parents(const char *path, char *err, size_t errlen);

/* The CSV directory dir, made if it is missing (with its parents, as
 * mkdir -p), and checked to be writable. 0, or -1 with "DIR: reason" in err. */
int out_make_dir(const char *dir, char *err, size_t errlen);

/* Why no file can be made in the directory of path (or in path, a
 * directory: is_dir), in words, from errno e, to err: "PATH: the file
 * cannot be written: the directory DIR gives you no permission to make
 * files". */
void out_cannot_make(const char *path, int is_dir, int e, char *err,
                     size_t errlen);

#endif /* FRETWEAR_CLI_OUTPUT_H */
