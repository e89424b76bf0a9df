/*
 * Tabulated profiles for case files: numbers from inline lists and from a
 * two-column CSV file. The library checks the points themselves (x[0] = 0,
 * ascending, f non-decreasing, ...) and names the bad entry.
 */
#include "profile_input.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest CSV line accepted. */
#define CSV_LINE 512

static int push(number_list *l, double v) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 64;
    double *nv = realloc(l->v, cap * sizeof *nv);
    if (nv == NULL)
      return -1;
    l->v = nv;
    l->cap = cap;
  }
  l->v[l->n++] = v;
  return 0;
}

/* The number in [p, p + len) without surrounding blanks; NULL on success,
 * else what is wrong (the entry is copied to tok for the message). */
static const char *number_of(const char *p, size_t len, char *tok,
                             size_t cap, double *out) {
  char *end;
  while (len > 0 && isspace((unsigned char)*p)) {
    p++;
    len--;
  }
  while (len > 0 && isspace((unsigned char)p[len - 1]))
    len--;
  if (len >= cap)
    len = cap - 1;
  memcpy(tok, p, len);
  tok[len] = '\0';
  if (len == 0)
    return "empty entry";
  errno = 0;
  *out = strtod(tok, &end);
  if (*end != '\0')
    return "not a number";
  if (!isfinite(*out) || errno == ERANGE)
    return "not a finite number";
  return NULL;
}

int number_list_append(number_list *l, const char *text, char *err,
                       size_t errlen) {
  const char *p = text;
  for (;;) {
    size_t len = strcspn(p, ",");
    char tok[64];
    double v;
    const char *why = number_of(p, len, tok, sizeof tok, &v);
    if (why != NULL) {
      snprintf(err, errlen, "entry '%s': %s", tok, why);
      return -1;
    }
    if (push(l, v) != 0) {
      snprintf(err, errlen, "out of memory");
      return -1;
    }
    p += len;
    if (*p == '\0')
      return 0;
    p++;
    if (p[strspn(p, " \t\r\n")] == '\0')
      return 0; /* a trailing comma: the list goes on on the next line */
  }
}

int profile_csv_read(const char *path, number_list *x, number_list *f,
                     char *err, size_t errlen) {
  FILE *fp = fopen(path, "r");
  char line[CSV_LINE];
  int lineno = 0, rc = 0, header_seen = 0;
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  while (rc == 0 && fgets(line, sizeof line, fp) != NULL) {
    const char *p = line, *why = NULL;
    char tok[64] = "";
    double vx = 0, vf = 0;
    size_t len = strlen(line), comma;
    lineno++;
    if (len + 1 == sizeof line && line[len - 1] != '\n') {
      snprintf(err, errlen, "%s:%d: line longer than %d characters", path,
               lineno, CSV_LINE - 2);
      rc = -1;
      break;
    }
    while (isspace((unsigned char)*p))
      p++;
    if (*p == '\0' || *p == '#')
      continue;
    comma = strcspn(p, ",");
    why = p[comma] != ',' ? "expected two columns x,f"
                          : number_of(p, comma, tok, sizeof tok, &vx);
    if (why == NULL) {
      const char *q = p + comma + 1;
      if (strchr(q, ',') != NULL)
        why = "expected two columns x,f";
      else
        why = number_of(q, strlen(q), tok, sizeof tok, &vf);
    }
    if (why != NULL && x->n == 0 && !header_seen) {
      header_seen = 1; /* "x,f" or similar */
      continue;
    }
    if (why != NULL) {
      snprintf(err, errlen, "%s:%d: %s%s%s%s", path, lineno, why,
               tok[0] ? " ('" : "", tok, tok[0] ? "')" : "");
      rc = -1;
    } else if (push(x, vx) != 0 || push(f, vf) != 0) {
      snprintf(err, errlen, "out of memory");
      rc = -1;
    }
  }
  if (rc == 0 && ferror(fp)) {
    snprintf(err, errlen, "%s: read error: %s", path, strerror(errno));
    rc = -1;
  }
  fclose(fp);
  return rc;
}

void number_list_free(number_list *l) {
  free(l->v);
  memset(l, 0, sizeof *l);
}
