/*
 * The files of one run: opened before it, and after it what was written,
 * removed and not written, on stderr (run_outputs.h).
 */
#include "run_outputs.h"

#include <string.h>
#include <unistd.h>

#include "interrupt.h"
#include "number_format.h"
#include "output_clash.h"
#include "output_foreign.h"
#include "profile_set.h"
#include "profile_staging.h"
#include "summary.h"

/* Whether path names a file (not standard output). */
static int exists(const char *path) {
  return path != NULL && strcmp(path, "-") != 0 && access(path, F_OK) == 0;
}

/* The run's inputs, which a CSV directory's earlier profiles never
 * include (NULL-terminated, in keep[3]). */
static void inputs(const char *path, const case_file *cf, const char **keep) {
  keep[0] = path;
  keep[1] = cf->profile_table ? cf->table.file : NULL;
  keep[2] = NULL;
}

/* After a failed run that replaces no earlier file: the history up to the
 * failure (its last line "# the run failed after N = ...: ..."), the
 * profiles so far moved into the CSV directory, and what was written and
 * not, to stderr. */
static void keep_partial(run_outputs *o, const char *path,
                         const case_file *cf, const run_result *res,
                         const run_options *opt, const char *why) {
  char err[CLI_ERR_LEN] = "", at[32];
  const run_record *last = res->n_history > 0
                               ? &res->history[res->n_history - 1] : NULL;
  const char *keep[3];
  int history = 0, profiles = 0;
  size_t removed;
  inputs(path, cf, keep);
  if (o->history != NULL && last != NULL) {
    number_format_cycles(at, sizeof at, last->N);
    summary_write_history(cf, res, o->history_out.fp);
    fprintf(o->history_out.fp, "# the run %s after N = %s: %s\n",
            interrupt_caught() ? "was interrupted" : "failed", at, why);
    history = out_commit(&o->history_out, err, sizeof err) == 0;
  }
  if (opt->csv_dir != NULL && last != NULL) {
    char perr[CLI_ERR_LEN] = "";
    profiles = profile_staging_commit(keep, &removed, perr, sizeof perr) == 0;
    if (!profiles)
      fprintf(stderr, "fretwear: %s: %s\n", path, perr);
  }
  fprintf(stderr, "fretwear: %s: written:", path);
  if (profiles) {
    number_format_cycles(at, sizeof at, last->N);
    fprintf(stderr, " the profiles in %s up to N = %s (%zu file%s);",
            opt->csv_dir, at, res->n_history, res->n_history == 1 ? "" : "s");
  }
  if (history)
    fprintf(stderr, " the history %s with the %zu rows up to the %s (its "
            "last line says the run %s);", o->history, res->n_history,
            interrupt_caught() ? "interruption" : "failure",
            interrupt_caught() ? "was interrupted" : "failed");
  if (!profiles && !history)
    fprintf(stderr, " nothing;");
  fprintf(stderr, " not written:");
  if (o->json != NULL)
    fprintf(stderr, " the JSON %s;", o->json);
  if (o->history != NULL && !history && err[0] != '\0')
    fprintf(stderr, " the history %s (%s);", o->history, err);
  else if (o->history != NULL && !history)
    fprintf(stderr, " the history %s;", o->history);
  fprintf(stderr, " the table row\n");
}

/* After a failed run into outputs that hold an earlier run's files: those
 * kept as they were, this run's partial ones not, said on stderr. */
static void keep_earlier(run_outputs *o, const char *path,
                         const case_file *cf, const run_result *res,
                         const run_options *opt) {
  char at[32];
  const char *sep = "";
  fprintf(stderr, "fretwear: %s: kept as they were, the files of an earlier "
          "run:", path);
  if (exists(o->json)) {
    fprintf(stderr, " the JSON %s", o->json);
    sep = ";";
  }
  if (exists(o->history)) {
    fprintf(stderr, "%s the history %s", sep, o->history);
    sep = ";";
  }
  if (o->earlier_profiles > 0)
    fprintf(stderr, "%s the %zu profile file%s of %s in %s", sep,
            o->earlier_profiles, o->earlier_profiles == 1 ? "" : "s",
            cf->name, opt->csv_dir);
  fprintf(stderr, ";");
  if (res->n_history > 0) {
    number_format_cycles(at, sizeof at, res->history[res->n_history - 1].N);
    fprintf(stderr, " not kept, so that the files of these names stay one "
            "run's: this run's %s%s%s up to N = %s (to keep a partial "
            "run, give outputs that hold no earlier files);",
            o->history != NULL ? "history" : "",
            o->history != NULL && opt->csv_dir != NULL ? " and " : "",
            opt->csv_dir != NULL ? "profiles" : "", at);
  }
  fprintf(stderr, " not written: %sthe table row\n",
          o->json != NULL ? "this run's JSON, " : "");
}

void run_outputs_failed(run_outputs *o, const char *path,
                        const case_file *cf, const run_result *res,
                        const run_options *opt, const char *why) {
  if (o->earlier)
    keep_earlier(o, path, cf, res, opt);
  else
    keep_partial(o, path, cf, res, opt, why);
  run_outputs_close(o);
}

/* Before a run into a CSV directory that holds profiles of an earlier run
 * of the case: say that they go as one set when the run completes, and
 * that a failed or interrupted run keeps none of its own, on stderr. */
static void note_earlier_profiles(const char *path, const case_file *cf,
                                  const char *dir, size_t n, unsigned kinds) {
  static const struct {
    unsigned kind;
    const char *suffix;
  } KINDS[] = {{PROFILE_SET_N, "_N*.csv"},
               {PROFILE_SET_STEADY, "_steady.csv"},
               {PROFILE_SET_INF, "_inf.csv"}};
  const char *sep = "";
  size_t i;
  fprintf(stderr, "fretwear: %s: note: %s holds %zu profile file%s of an "
          "earlier run of %s (", path, dir, n, n == 1 ? "" : "s", cf->name);
  for (i = 0; i < sizeof KINDS / sizeof *KINDS; i++)
    if (kinds & KINDS[i].kind) {
      fprintf(stderr, "%s%s%s", sep, cf->name, KINDS[i].suffix);
      sep = ", ";
    }
  fprintf(stderr, "); this run replaces them as one set when it completes; "
          "if it fails or is interrupted, they and the earlier JSON and "
          "history are kept as they are, and none of this run's results "
          "(to keep those too, give this run another --csv-dir, --json and "
          "--history)\n");
}

/* Refuse a CSV directory whose profiles of the case's name came from
 * another case file (as its <name>_source.txt says): -1 with the fix in
 * err, or 0. */
static int other_source(const char *path, const case_file *cf,
                        const char *dir, char *err, size_t errlen) {
  char was[1024], is[1024];
  if (profile_staging_source(dir, cf->name, was, sizeof was) != 0)
    return 0; /* no record: the set of an earlier run of this case */
  profile_staging_absolute(path, is, sizeof is);
  if (strcmp(was, is) == 0)
    return 0;
  char msg[2048]; /* room for every part: err may then cut it short */
  snprintf(msg, sizeof msg, "%s holds the profiles of another case file of "
           "the name %s, %.300s (as %s/%s_source.txt says), which this run "
           "would replace: give this case another --csv-dir (or, if that "
           "file is this one moved, remove %s/%s_source.txt)", dir, cf->name,
           was, dir, cf->name, dir, cf->name);
  size_t len = strlen(msg) < errlen ? strlen(msg) : errlen - 1;
  memcpy(err, msg, len);
  err[len] = '\0';
  return -1;
}

int run_outputs_keep_profiles(run_outputs *o, const char *path,
                              const case_file *cf, char *err,
                              size_t errlen) {
  const char *keep[3];
  inputs(path, cf, keep);
  return profile_staging_commit(keep, &o->profiles_removed, err, errlen);
}

/* After a complete run that removed an earlier run's profiles: the files
 * written and those removed, one line on stderr (a run that replaced
 * nothing is quiet on stderr: its table row says it is done). */
void run_outputs_written(const run_outputs *o, const char *path,
                         const case_file *cf, const run_result *res,
                         const run_options *opt) {
  const char *sep = "";
  int json = o->json != NULL && strcmp(o->json, "-") != 0;
  int history = o->history != NULL && strcmp(o->history, "-") != 0;
  if (o->profiles_removed == 0)
    return;
  fprintf(stderr, "fretwear: %s: written:", path);
  if (json) {
    fprintf(stderr, " the JSON %s", o->json);
    sep = ";";
  }
  if (history) {
    fprintf(stderr, "%s the history %s (%zu rows)", sep, o->history,
            res->n_history);
    sep = ";";
  }
  fprintf(stderr, "%s the profiles in %s (%zu file%s), in place of the %zu "
          "profile file%s of %s an earlier run had left there\n", sep,
          opt->csv_dir, res->n_history, res->n_history == 1 ? "" : "s",
          o->profiles_removed, o->profiles_removed == 1 ? "" : "s", cf->name);
}

void run_outputs_close(run_outputs *o) {
  out_abort(&o->json_out);
  out_abort(&o->history_out);
  profile_staging_discard();
}

int run_outputs_open(run_outputs *o, const char *path, const case_file *cf,
                     const run_options *opt, const char **stage) {
  char err[CLI_ERR_LEN] = "";
  const char *keep[3];
  clash_outputs outs = {o->json, o->history, opt->csv_dir, NULL};
  *stage = NULL;
  inputs(path, cf, keep);
  o->earlier_profiles =
      opt->csv_dir != NULL
          ? profile_set_count(opt->csv_dir, cf->name, keep, &o->earlier_kinds)
          : 0;
  o->earlier = exists(o->json) || exists(o->history) ||
               o->earlier_profiles > 0;
  if (output_clash(cf, path, NULL, &outs, err, sizeof err) != 0 ||
      output_foreign("--json", o->json, FOREIGN_JSON, err, sizeof err) ||
      output_foreign("--history", o->history, FOREIGN_HISTORY, err,
                     sizeof err) ||
      (o->json != NULL &&
       out_open(&o->json_out, o->json, err, sizeof err) != 0) ||
      (o->history != NULL &&
       out_open(&o->history_out, o->history, err, sizeof err) != 0) ||
      (opt->csv_dir != NULL &&
       (profile_set_check(opt->csv_dir, cf->name, keep, err, sizeof err) !=
            0 ||
        out_make_dir(opt->csv_dir, err, sizeof err) != 0 ||
        (o->earlier_profiles > 0 &&
         other_source(path, cf, opt->csv_dir, err, sizeof err) != 0) ||
        profile_staging_open(opt->csv_dir, cf->name, path,
                             case_file_n_records(cf), stage, err,
                             sizeof err) != 0))) {
    fprintf(stderr, "fretwear: %s: %s (nothing was run)\n", path, err);
    run_outputs_close(o);
    return -1;
  }
  if (o->earlier_profiles > 0)
    note_earlier_profiles(path, cf, opt->csv_dir, o->earlier_profiles,
                          o->earlier_kinds);
  return 0;
}
