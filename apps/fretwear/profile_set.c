/*
 * The profile CSVs of one case in a directory, found and removed
 * (profile_set.h).
 */
#include "profile_set.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output_foreign.h"

unsigned profile_set_member(const char *name, const char *file) {
  size_t len = strlen(name);
  const char *rest;
  if (strncmp(file, name, len) != 0 || file[len] != '_')
    return 0;
  rest = file + len + 1;
  if (strcmp(rest, "steady.csv") == 0)
    return PROFILE_SET_STEADY;
  if (strcmp(rest, "inf.csv") == 0)
    return PROFILE_SET_INF;
  if (*rest++ != 'N' || *rest < '0' || *rest > '9')
    return 0;
  while (*rest >= '0' && *rest <= '9')
    rest++;
  return strcmp(rest, ".csv") == 0 ? PROFILE_SET_N : 0;
}

/* Whether path is the same file as one of keep (NULL: none). */
static int kept(const char *path, const char *const *keep) {
  struct stat a, b;
  if (keep == NULL || stat(path, &a) != 0)
    return 0;
  for (; *keep != NULL; keep++)
    if (stat(*keep, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino)
      return 1;
  return 0;
}

/* What visit does with each profile CSV. */
enum { COUNT, REMOVE, CHECK };

/* Visit the profile CSVs of name in dir but those of keep: count them
 * and their kinds, with REMOVE unlink them (stopping at the first that
 * cannot be), with CHECK stop at the first that fretwear did not write. */
static int visit(const char *dir, const char *name, const char *const *keep,
                 int what, size_t *n, unsigned *kinds, char *err,
                 size_t errlen) {
  DIR *d = opendir(dir);
  struct dirent *e;
  int rc = 0;
  *n = 0;
  *kinds = 0;
  if (d == NULL)
    return 0; /* nothing there to be stale */
  while (rc == 0 && (e = readdir(d)) != NULL) {
    char path[4096];
    unsigned kind = profile_set_member(name, e->d_name);
    if (kind == 0)
      continue;
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (kept(path, keep))
      continue;
    if (what == CHECK) {
      char option[4200];
      snprintf(option, sizeof option, "--csv-dir %s:", dir);
      if (output_foreign(option, path, FOREIGN_PROFILE, err, errlen) != 0)
        rc = -1;
    } else if (what == REMOVE) {
      if (unlink(path) != 0 && errno != ENOENT) {
        snprintf(err, errlen, "%s: cannot remove this profile of an earlier "
                 "run: %s", path, strerror(errno));
        rc = -1;
        continue;
      }
    }
    (*n)++;
    *kinds |= kind;
  }
  closedir(d);
  return rc;
}

size_t profile_set_count(const char *dir, const char *name,
                         const char *const *keep, unsigned *kinds) {
  size_t n;
  char err[8];
  visit(dir, name, keep, COUNT, &n, kinds, err, sizeof err);
  return n;
}

int profile_set_check(const char *dir, const char *name,
                      const char *const *keep, char *err, size_t errlen) {
  size_t n;
  unsigned kinds;
  return visit(dir, name, keep, CHECK, &n, &kinds, err, errlen);
}

int profile_set_remove(const char *dir, const char *name,
                       const char *const *keep, size_t *removed, char *err,
                       size_t errlen) {
  unsigned kinds;
  return visit(dir, name, keep, REMOVE, removed, &kinds, err, errlen);
}
