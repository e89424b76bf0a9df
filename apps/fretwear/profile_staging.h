/*
 * The profile CSVs of a run, written into a staging directory inside the
 * --csv-dir (DIR/<case>.tmp-XXXXXX) and moved into the --csv-dir only
 * when they are kept: so an earlier run's set there is unchanged until
 * this run completes, and the directory never holds two runs' profiles.
 * With the set a file DIR/<case>_source.txt names the case file it came
 * from, so that a case of the same name from another file is refused
 * rather than replacing it. One staging directory per process.
 */
#ifndef FRETWEAR_CLI_PROFILE_STAGING_H
#define FRETWEAR_CLI_PROFILE_STAGING_H

#include <stddef.h>

/* Make the staging directory for the profiles of the case named name
 * (case file case_path) in csv_dir, with room for max_files profiles.
 * Its path goes to *stage (valid until profile_staging_discard or
 * profile_staging_commit). 0, or -1 with "DIR: reason" in err. */
int profile_staging_open(const char *csv_dir, const char *name,
                         const char *case_path, size_t max_files,
                         const char **stage, char *err, size_t errlen);

/* Note the profile file path (complete, in the staging directory). */
void profile_staging_note(const char *path);

/* The profiles of the staging directory moved into the CSV directory
 * (first the case's earlier set there removed, but none of keep, the
 * run's inputs, NULL-terminated), DIR/<case>_source.txt written, the
 * staging directory removed; how many earlier profiles were removed to
 * *removed. 0, or -1 with the reason in err. */
int profile_staging_commit(const char *const *keep, size_t *removed,
                           char *err, size_t errlen);

/* The staging directory and its profiles removed (nothing if none). */
void profile_staging_discard(void);

/* The same from a signal handler: only unlink and rmdir
 * (async-signal-safe). */
void profile_staging_discard_now(void);

/* The case file the profiles of name in csv_dir came from, as its
 * DIR/<name>_source.txt names it, to path (cap bytes); 0, or -1 if no
 * such file names one. */
int profile_staging_source(const char *csv_dir, const char *name,
                           char *path, size_t cap);

/* The absolute path of the case file path (as realpath; path itself if
 * that fails) to out. */
void profile_staging_absolute(const char *path, char *out, size_t cap);

#endif /* FRETWEAR_CLI_PROFILE_STAGING_H */
