/*
 * The files of one run of a case (--json, --history, --csv-dir), as one
 * set: checked and opened before the run, a note if the CSV directory
 * holds an earlier run's profiles of the case; after a failed run the
 * partial history written, an earlier JSON of another run removed, and
 * what was written, removed and not written said on stderr; after a
 * complete run that replaced an earlier run's profiles, what it wrote.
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
} run_outputs;

/* Check and open o's outputs for the case file path: none the same file
 * as another or as an input, each one writable (its temporary file made,
 * the CSV directory made); a note on stderr if the CSV directory holds
 * profiles of an earlier run of the case. 0, or -1 (said on stderr,
 * "(nothing was run)"). */
int run_outputs_open(run_outputs *o, const char *path, const case_file *cf,
                     const run_options *opt);

/* After a failed or interrupted run (why: its reason): the history up to
 * the failure to o's history file, with a last line "# the run failed
 * after N = ...: why" (or "was interrupted"); an earlier JSON of o's name
 * removed if this run wrote any file; and which outputs were written,
 * removed and not written, one line on stderr. */
void run_outputs_failed(run_outputs *o, const char *path,
                        const case_file *cf, const run_result *res,
                        const run_options *opt, const char *why);

/* After a complete run that removed an earlier run's profiles: the files
 * written and those removed, one line on stderr (nothing otherwise). */
void run_outputs_written(const run_outputs *o, const char *path,
                         const case_file *cf, const run_result *res,
                         const run_options *opt);

#endif /* FRETWEAR_CLI_RUN_OUTPUTS_H */
