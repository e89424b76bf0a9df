/*
 * A run's profiles staged in a directory of their own and moved into the
 * --csv-dir when kept (profile_staging.h).
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "profile_staging.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "output.h"
#include "profile_set.h"

/* The staging directory (dir[0] = '\0': none), where it goes and the
 * profiles in it; files[0 .. n) are read by the signal handler, so an
 * entry is complete before n counts it. */
static char dir[4096], csv_dir[4096], name[1024], source[4096];
static char **files;
static size_t cap;
static volatile sig_atomic_t n;

/* The source file's name in the CSV directory. */
static int source_path(const char *in, const char *case_name, char *out,
                       size_t outcap) {
  int len = snprintf(out, outcap, "%s/%s_source.txt", in, case_name);
  return len < 0 || (size_t)len >= outcap ? -1 : 0;
}

void profile_staging_absolute(const char *path, char *out, size_t outcap) {
  char *real = realpath(path, NULL);
  snprintf(out, outcap, "%s", real != NULL ? real : path);
  free(real);
}

int profile_staging_open(const char *in, const char *case_name,
                         const char *case_path, size_t max_files,
                         const char **stage, char *err, size_t errlen) {
  int len = snprintf(dir, sizeof dir, "%s/%s.tmp-XXXXXX", in, case_name);
  if (len < 0 || (size_t)len >= sizeof dir) {
    snprintf(err, errlen, "%s: the name is too long", in);
    dir[0] = '\0';
    return -1;
  }
  files = calloc(max_files > 0 ? max_files : 1, sizeof *files);
  if (files == NULL || mkdtemp(dir) == NULL) {
    if (files == NULL)
      snprintf(err, errlen, "out of memory");
    else
      out_cannot_make(in, 1, errno, err, errlen);
    free(files);
    files = NULL;
    dir[0] = '\0';
    return -1;
  }
  cap = max_files;
  n = 0;
  snprintf(csv_dir, sizeof csv_dir, "%s", in);
  snprintf(name, sizeof name, "%s", case_name);
  profile_staging_absolute(case_path, source, sizeof source);
  *stage = dir;
  return 0;
}

void profile_staging_note(const char *path) {
  char *copy;
  if (dir[0] == '\0' || (size_t)n >= cap || (copy = strdup(path)) == NULL)
    return; /* not staged: profile_staging_commit finds it missing */
  files[n] = copy;
  n = n + 1;
}

/* The staging directory's bookkeeping freed. */
static void forget(void) {
  size_t i;
  for (i = 0; files != NULL && i < (size_t)n; i++)
    free(files[i]);
  free(files);
  files = NULL;
  n = 0;
  dir[0] = '\0';
}

void profile_staging_discard_now(void) {
  size_t i;
  if (dir[0] == '\0')
    return;
  for (i = 0; i < (size_t)n; i++)
    unlink(files[i]);
  rmdir(dir);
}

void profile_staging_discard(void) {
  profile_staging_discard_now();
  forget();
}

/* DIR/<case>_source.txt, naming the case file of the set. */
static int write_source(char *err, size_t errlen) {
  char path[4096];
  out_file o;
  if (source_path(csv_dir, name, path, sizeof path) != 0) {
    snprintf(err, errlen, "%s: the name is too long", csv_dir);
    return -1;
  }
  if (out_open(&o, path, err, errlen) != 0)
    return -1;
  fprintf(o.fp, "# the case file of the profiles %s_*.csv in this "
          "directory (fretwear)\n%s\n", name, source);
  return out_commit(&o, err, errlen);
}

int profile_staging_commit(const char *const *keep, size_t *removed,
                           char *err, size_t errlen) {
  size_t i;
  int rc = 0;
  *removed = 0;
  if (dir[0] == '\0')
    return 0;
  if (profile_set_remove(csv_dir, name, keep, removed, err, errlen) != 0)
    rc = -1;
  for (i = 0; rc == 0 && i < (size_t)n; i++) {
    char to[8192];
    const char *base = strrchr(files[i], '/') + 1;
    snprintf(to, sizeof to, "%s/%s", csv_dir, base);
    if (rename(files[i], to) != 0) {
      snprintf(err, errlen, "%s: cannot move it to %s: %s", files[i], to,
               strerror(errno));
      rc = -1;
    }
  }
  if (rc == 0)
    rc = write_source(err, errlen);
  profile_staging_discard();
  return rc;
}

int profile_staging_source(const char *in, const char *case_name, char *path,
                           size_t pathcap) {
  char file[4096], line[4096];
  FILE *fp;
  int rc = -1;
  if (source_path(in, case_name, file, sizeof file) != 0 ||
      (fp = fopen(file, "r")) == NULL)
    return -1;
  while (rc != 0 && fgets(line, sizeof line, fp) != NULL) {
    line[strcspn(line, "\r\n")] = '\0';
    if (line[0] != '#' && line[0] != '\0') {
      snprintf(path, pathcap, "%s", line);
      rc = 0;
    }
  }
  fclose(fp);
  return rc;
}
