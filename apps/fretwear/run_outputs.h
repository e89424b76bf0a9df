/*
 * The files of one run of a case (--json, --history, --csv-dir), as one
 * set: checked and opened before the run, a note if the CSV directory
 * holds an earlier run's profiles of the case; files of an earlier run
 * kept until the run completes, and after a failed run either they (if
 * there were any) or the partial history and profiles, what was kept
 * said on stderr; after a complete run that replaced an earlier run's
 * profiles, what it wrote.
 */
#ifndef FRETWEAR_CLI_RUN_OUTPUTS_H
#define FRETWEAR_CLI_RUN_OUTPUTS_H

#include "case_file.h"
#include "output.h"
#include "run.h"

/* The outputs of a run, opened before it starts. */
typedef struct {
  const char *json, *history; /* NULL: not asked for; "-": stdout */
  out_file json_out, history_out;
  int earlier;             /* a file of the outputs' names was there */
  size_t earlier_profiles; /* profiles of the case in the CSV directory */
  unsigned earlier_kinds;  /* their kinds (PROFILE_SET_* bits) */
  size_t profiles_removed; /* of them, removed when the run completed */
} run_outputs;

/* Check and open o's outputs for the case file path: none the same file
 * as another or as an input, each one writable (its temporary file made,
 * the CSV directory made and its staging directory for the run's
 * profiles, to *stage: the run writes its profiles there); refused if the
 * CSV directory holds profiles of the case's name from another case file;
 * a note on stderr if it holds profiles of an earlier run of the case. 0,
 * or -1 (said on stderr, "(nothing was run)"). */
int run_outputs_open(run_outputs *o, const char *path, const case_file *cf,
                     const run_options *opt, const char **stage);

/* After a failed or interrupted run (why: its reason): if o's names held
 * no earlier file, the history up to the failure to o's history file,
 * with a last line "# the run failed after N = ...: why" (or "was
 * interrupted"), and the profiles so far moved into the CSV directory;
 * else the earlier files kept as they were and nothing of this run; which
 * files were written, kept and not, one line on stderr; o closed. */
void run_outputs_failed(run_outputs *o, const char *path,
                        const case_file *cf, const run_result *res,
                        const run_options *opt, const char *why);

/* After a complete run: its profiles moved into the CSV directory (the
 * case's earlier set there removed first) with <case>_source.txt. 0, or
 * -1 with the reason in err. */
int run_outputs_keep_profiles(run_outputs *o, const char *path,
                              const case_file *cf, char *err,
                              size_t errlen);

/* After a complete run that removed an earlier run's profiles: the files
 * written and those removed, one line on stderr (nothing otherwise). */
void run_outputs_written(const run_outputs *o, const char *path,
                         const case_file *cf, const run_result *res,
                         const run_options *opt);

/* What is still open of o (temporary files, staged profiles) removed. */
void run_outputs_close(run_outputs *o);

#endif /* FRETWEAR_CLI_RUN_OUTPUTS_H */
