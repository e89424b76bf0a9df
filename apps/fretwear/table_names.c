/*
 * The names of the cases in a table, told apart by their paths
 * (table_names.h).
 */
#include "table_names.h"

#include <stdlib.h>
#include <string.h>

/* The start of the last k components of path (its extension aside). */
static const char *last_parts(const char *path, size_t k) {
  const char *at = path + strlen(path);
  while (at > path) {
    if (at[-1] == '/' && --k == 0)
      return at;
    at--;
  }
  return path;
}

/* The length of the tail of path from start, without the extension of
 * its last component. */
static size_t without_extension(const char *start) {
  const char *slash = strrchr(start, '/');
  const char *dot = strrchr(slash != NULL ? slash + 1 : start, '.');
  return dot != NULL && dot != (slash != NULL ? slash + 1 : start)
             ? (size_t)(dot - start) : strlen(start);
}

/* Whether the last k components of a and b are the same. */
static int same_tail(const char *a, const char *b, size_t k) {
  const char *ta = last_parts(a, k), *tb = last_parts(b, k);
  size_t la = without_extension(ta), lb = without_extension(tb);
  return la == lb && strncmp(ta, tb, la) == 0;
}

/* How many components of path (at least 1) tell case i from the other
 * cases of its name. */
static size_t parts_needed(const case_file *cf, size_t n, size_t i) {
  size_t k = 1, j;
  const char *p = cf[i].path;
  for (;;) {
    int clash = 0;
    for (j = 0; j < n; j++)
      if (j != i && strcmp(cf[j].name, cf[i].name) == 0 &&
          same_tail(p, cf[j].path, k))
        clash = 1;
    if (!clash || last_parts(p, k) == p)
      return k;
    k++;
  }
}

char **table_names(const case_file *cf, size_t n) {
  char **names = calloc(n > 0 ? n : 1, sizeof *names);
  size_t i;
  if (names == NULL)
    return NULL;
  for (i = 0; i < n; i++) {
    size_t k = parts_needed(cf, n, i);
    const char *tail = last_parts(cf[i].path, k);
    size_t len = without_extension(tail);
    if (k == 1) { /* the case's own name */
      tail = cf[i].name;
      len = strlen(tail);
    }
    names[i] = malloc(len + 1);
    if (names[i] == NULL) {
      table_names_free(names, n);
      return NULL;
    }
    memcpy(names[i], tail, len);
    names[i][len] = '\0';
  }
  return names;
}

void table_names_free(char **names, size_t n) {
  size_t i;
  for (i = 0; names != NULL && i < n; i++)
    free(names[i]);
  free(names);
}
