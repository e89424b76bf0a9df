/*
 * The profile CSVs of one case in a --csv-dir, as one set: the files named
 * as run_csv_path names them (<case>_N<N>.csv, <case>_steady.csv,
 * <case>_inf.csv), found and removed so that the directory never holds
 * the profiles of two runs of a case at once.
 */
#ifndef FRETWEAR_CLI_PROFILE_SET_H
#define FRETWEAR_CLI_PROFILE_SET_H

#include <stddef.h>

/* The kinds of profile CSV, as bits. */
enum {
  PROFILE_SET_N = 1,      /* <case>_N<N>.csv */
  PROFILE_SET_STEADY = 2, /* <case>_steady.csv */
  PROFILE_SET_INF = 4     /* <case>_inf.csv */
};

/* Which kind of profile CSV of the case named name file (a name without
 * directory) is: PROFILE_SET_N, _STEADY or _INF, or 0 if it is none. */
unsigned profile_set_member(const char *name, const char *file);

/* How many profile CSVs of the case named name dir holds, not counting
 * those of keep (as profile_set_remove; 0 if dir cannot be read), and
 * the kinds among them to *kinds (PROFILE_SET_* bits). */
size_t profile_set_count(const char *dir, const char *name,
                         const char *const *keep, unsigned *kinds);

/* Remove the profile CSVs of the case named name from dir, but none that
 * is one of the files keep (NULL-terminated: the inputs of the run, such
 * as its case file and profile table); how many were removed goes to
 * *removed. 0, or -1 with "DIR/FILE: reason" in err. */
int profile_set_remove(const char *dir, const char *name,
                       const char *const *keep, size_t *removed, char *err,
                       size_t errlen);

/* Whether every profile CSV of the case named name in dir (but those of
 * keep) is one fretwear wrote (empty, or begun as a profile CSV is): 0,
 * or -1 with the first that is not in err ("--csv-dir prof: prof/c_N0.csv
 * holds something other than a profile CSV of fretwear (...)"). */
int profile_set_check(const char *dir, const char *name,
                      const char *const *keep, char *err, size_t errlen);

#endif /* FRETWEAR_CLI_PROFILE_SET_H */
