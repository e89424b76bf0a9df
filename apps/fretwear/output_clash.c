/*
 * Outputs of one command that would be the same file as another output or
 * as one of its inputs (output_clash.h).
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "output_clash.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

typedef struct {
  char what[2 * PATH_MAX + 64]; /* "--json a.json" */
  char resolved[2 * PATH_MAX];  /* the absolute path, links followed */
  int input;                    /* read by the command, not written */
} named_file;

/* The file path resolves to: the realpath of its longest part that
 * exists, then the rest of its components ("." left out, ".." taking one
 * off), so that a.json and ./a.json in a directory still to be made are
 * one file. */
static void resolve(const char *path, char *out, size_t cap) {
  char head[PATH_MAX], real[PATH_MAX];
  size_t len = strlen(path), cut = len, used;
  if (len >= sizeof head) {
    snprintf(out, cap, "%s", path);
    return;
  }
  memcpy(head, path, len + 1);
  for (;;) { /* the longest existing head: path[0, cut) */
    head[cut] = '\0';
    if (realpath(cut > 0 ? head : ".", real) != NULL)
      break;
    if (cut == 0 || (cut == 1 && path[0] == '/')) { /* not even . or / */
      snprintf(out, cap, "%s", path);
      return;
    }
    while (cut > 0 && path[cut - 1] != '/')
      cut--;
    while (cut > 1 && path[cut - 1] == '/')
      cut--;
  }
  used = (size_t)snprintf(out, cap, "%s", strcmp(real, "/") ? real : "");
  while (cut < len && used < cap) {
    size_t start = cut, n;
    while (start < len && path[start] == '/')
      start++;
    for (cut = start; cut < len && path[cut] != '/'; cut++)
      ;
    n = cut - start;
    if (n == 0 || (n == 1 && path[start] == '.'))
      continue;
    if (n == 2 && path[start] == '.' && path[start + 1] == '.') {
      char *slash = strrchr(out, '/');
      used = slash != NULL ? (size_t)(slash - out) : 0;
      out[used] = '\0';
      continue;
    }
    used += (size_t)snprintf(out + used, cap - used, "/%.*s", (int)n,
                             path + start);
  }
}

/* what: "--json " (then the path) or, with the CSV directory dir, "the
 * profile CSV " (then the path and " of --csv-dir DIR"). */
static void add(named_file *f, size_t *n, const char *what, const char *path,
                const char *dir) {
  f[*n].input = 0;
  snprintf(f[*n].what, sizeof f[*n].what, "%s%s%s%s", what, path,
           dir != NULL ? " of --csv-dir " : "", dir != NULL ? dir : "");
  resolve(path, f[*n].resolved, sizeof f[*n].resolved);
  (*n)++;
}

/* An input of the command: the case file, its profile table, --points. */
static void add_input(named_file *f, size_t *n, const char *what,
                      const char *path) {
  add(f, n, what, path, NULL);
  f[*n - 1].input = 1;
}

int output_clash(const case_file *cf, const char *case_path,
                 const char *points, const clash_outputs *o, char *err,
                 size_t errlen) {
  size_t cap = cf->n_report + 8, n = 0, i, j, k;
  named_file *f = malloc(cap * sizeof *f);
  char path[PATH_MAX];
  int rc = 0;
  if (f == NULL) {
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  add_input(f, &n, "the case file ", case_path);
  if (cf->table.file[0] != '\0')
    add_input(f, &n, "the [profile] table ", cf->table.file);
  if (points != NULL)
    add_input(f, &n, "--points ", points);
  if (o->json != NULL && strcmp(o->json, "-") != 0)
    add(f, &n, "--json ", o->json, NULL);
  if (o->history != NULL && strcmp(o->history, "-") != 0)
    add(f, &n, "--history ", o->history, NULL);
  if (o->out != NULL && strcmp(o->out, "-") != 0)
    add(f, &n, "--out ", o->out, NULL);
  if (o->csv_dir != NULL) {
    for (k = 0; k <= cf->n_report; k++)
      if (run_csv_path(cf, o->csv_dir, RECORD_REPORT,
                       k == 0 ? 0.0 : cf->report[k - 1], path,
                       sizeof path) == 0)
        add(f, &n, "the profile CSV ", path, o->csv_dir);
    if (cf->report_steady &&
        run_csv_path(cf, o->csv_dir, RECORD_STEADY, 0, path,
                     sizeof path) == 0)
      add(f, &n, "the profile CSV ", path, o->csv_dir);
    if (cf->report_inf &&
        run_csv_path(cf, o->csv_dir, RECORD_INF, 0, path, sizeof path) == 0)
      add(f, &n, "the profile CSV ", path, o->csv_dir);
  }
  for (i = 0; i < n && rc == 0; i++)
    for (j = i + 1; j < n && rc == 0; j++)
      if (!(f[i].input && f[j].input) &&
          strcmp(f[i].resolved, f[j].resolved) == 0) {
        snprintf(err, errlen, "%s and %s are the same file: give them "
                 "different names", f[i].what, f[j].what);
        rc = -1;
      }
  free(f);
  return rc;
}
