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
#include "profile_set.h"
#include "summary.h"

/* " (an earlier file of that name is unchanged)" if path is a file. */
static const char *earlier(const char *path) {
  return strcmp(path, "-") != 0 && access(path, F_OK) == 0
             ? " (an earlier file of that name is unchanged)" : "";
}

/* After a failed run: the history up to the failure to o's history file
 * (its last line "# the run failed at N = ...: ..."), an earlier JSON of
 * o's name removed if this run wrote any file (so that the files on disk
 * are of one run), and which outputs were written, removed and not, to
 * stderr. */
void run_outputs_failed(run_outputs *o, const char *path,
                        const case_file *cf, const run_result *res,
                        const run_options *opt, const char *why) {
  char err[CLI_ERR_LEN] = "", at[32];
  const run_record *last = res->n_history > 0
                               ? &res->history[res->n_history - 1] : NULL;
  int history = 0, profiles = opt->csv_dir != NULL && last != NULL;
  int json_removed = 0;
  if (o->history != NULL && last != NULL) {
    number_format_cycles(at, sizeof at, last->N);
    summary_write_history(cf, res, o->history_out.fp);
    fprintf(o->history_out.fp, "# the run %s after N = %s: %s\n",
            interrupt_caught() ? "was interrupted" : "failed", at, why);
    history = out_commit(&o->history_out, err, sizeof err) == 0;
  }
  if (o->json != NULL && strcmp(o->json, "-") != 0 &&
      (history || profiles || res->profiles_removed > 0) &&
      access(o->json, F_OK) == 0)
    json_removed = unlink(o->json) == 0;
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
  if (res->profiles_removed > 0 || json_removed) {
    fprintf(stderr, " removed, as of an earlier run:");
    if (res->profiles_removed > 0)
      fprintf(stderr, " its %zu profile file%s of %s in %s (before this "
              "run's first);", res->profiles_removed,
              res->profiles_removed == 1 ? "" : "s", cf->name, opt->csv_dir);
    if (json_removed)
      fprintf(stderr, " its JSON %s;", o->json);
  }
  fprintf(stderr, " not written:");
  if (o->json != NULL)
    fprintf(stderr, " the JSON %s%s;", o->json,
            json_removed ? "" : earlier(o->json));
  if (o->history != NULL && !history && err[0] != '\0')
    fprintf(stderr, " the history %s (%s);", o->history, err);
  else if (o->history != NULL && !history)
    fprintf(stderr, " the history %s%s;", o->history, earlier(o->history));
  fprintf(stderr, " the table row\n");
}

/* Before a run into a CSV directory that holds profiles of an earlier run
 * of the case: say that they go as one set, on stderr. */
static void note_earlier_profiles(const char *path, const case_file *cf,
                                  const char *dir) {
  const char *keep[3] = {path, cf->profile_table ? cf->table.file : NULL,
                         NULL}; /* the inputs, as run_case keeps them */
  size_t n = profile_set_count(dir, cf->name, keep);
  if (n == 0)
    return;
  fprintf(stderr, "fretwear: %s: note: %s holds %zu profile file%s of an "
          "earlier run of %s (%s_N*.csv, %s_steady.csv, %s_inf.csv); this "
          "run replaces them as one set: they are removed when it writes its "
          "first profile (N = 0), also if it is then interrupted or fails\n",
          path, dir, n, n == 1 ? "" : "s", cf->name, cf->name, cf->name,
          cf->name);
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
  if (res->profiles_removed == 0)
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
  if (opt->csv_dir != NULL)
    fprintf(stderr, "%s the profiles in %s (%zu file%s)", sep, opt->csv_dir,
            res->n_history, res->n_history == 1 ? "" : "s");
  if (res->profiles_removed > 0)
    fprintf(stderr, "; removed, as of an earlier run: its %zu profile "
            "file%s of %s in %s (before this run's first)",
            res->profiles_removed,
            res->profiles_removed == 1 ? "" : "s", cf->name, opt->csv_dir);
  fputc('\n', stderr);
}

/* The outputs of run, checked before the run: none the same file as
 * another, each one writable (its temporary file made, the CSV directory
 * made). */
int run_outputs_open(run_outputs *o, const char *path, const case_file *cf,
                     const run_options *opt) {
  char err[CLI_ERR_LEN] = "";
  clash_outputs outs = {o->json, o->history, opt->csv_dir, NULL};
  if (output_clash(cf, path, NULL, &outs, err, sizeof err) != 0 ||
      (o->json != NULL &&
       out_open(&o->json_out, o->json, err, sizeof err) != 0) ||
      (o->history != NULL &&
       out_open(&o->history_out, o->history, err, sizeof err) != 0) ||
      (opt->csv_dir != NULL && out_make_dir(opt->csv_dir, err, sizeof err))) {
    fprintf(stderr, "fretwear: %s: %s (nothing was run)\n", path, err);
    out_abort(&o->json_out);
    out_abort(&o->history_out);
    return -1;
  }
  if (opt->csv_dir != NULL)
    note_earlier_profiles(path, cf, opt->csv_dir);
  return 0;
}

