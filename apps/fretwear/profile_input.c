/*
 * Tabulated profiles for case files: numbers from inline lists and from a
 * text file of columns (a CSV file, a European one with ';' and decimal
 * commas, or a profilometer export). The library checks the points
 * themselves (x[0] = 0, ascending, f non-decreasing, ...) and names the
 * bad entry.
 */
#include "profile_input.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "byte_order_mark.h"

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

/* Whether every comma of line is between two digits (0,01): commas that
 * can only be decimal commas. */
static int commas_decimal(const char *line) {
  const char *p;
  for (p = strchr(line, ','); p != NULL; p = strchr(p + 1, ','))
    if (!(p > line && isdigit((unsigned char)p[-1]) &&
          isdigit((unsigned char)p[1])))
      return 0;
  return 1;
}

/* The separators of line's fields: semicolons if it has one (a European
 * CSV export, whose numbers have decimal commas); each tab if it has two
 * in a row (an empty cell of a tab-separated export); tabs and blanks if it
 * has a tab and its commas can only be decimal commas (a European
 * tab-separated export); else commas if it has one (blanks around the
 * fields are trimmed later); else runs of blanks and tabs. *decimal: the
 * commas are decimal commas. */
static const char *separators(const char *line, int *decimal) {
  *decimal = 1;
  if (strchr(line, ';') != NULL)
    return ";\r\n";
  if (strstr(line, "\t\t") != NULL) {
    /* a tab-separated export with an empty cell: each tab separates, so
     * that the empty cell is not read from the next column */
    *decimal = commas_decimal(line);
    return "\t\r\n";
  }
  if (strchr(line, '\t') != NULL && commas_decimal(line))
    return " \t\r\n";
  *decimal = 0;
  return strchr(line, ',') != NULL ? ",\r\n" : " \t\r\n";
}

/* Cut line into fields at its separators. Returns the number of fields (at
 * most cap); field k is [start[k], start[k] + len[k]). */
static size_t split_fields(const char *line, const char **start, size_t *len,
                           size_t cap) {
  const char *p = line;
  int decimal;
  const char *seps = separators(line, &decimal);
  size_t n = 0;
  if (seps[0] == ' ')
    p += strspn(p, " \t");
  while (n < cap && *p != '\0' && *p != '\r' && *p != '\n') {
    size_t l = strcspn(p, seps);
    start[n] = p;
    len[n++] = l;
    p += l;
    if (seps[0] != ' ') {
      if (*p != seps[0])
        break;
      p++;
      if (*p == '\0' || *p == '\r' || *p == '\n') { /* "x,f," or "x;f;" */
        if (n < cap) {
          start[n] = p;
          len[n++] = 0;
        }
        break;
      }
    } else {
      p += strspn(p, " \t");
    }
  }
  return n;
}

/* A point line starts with a number (sign, digit or point); anything else
 * before the first point is a header. */
static int starts_numeric(const char *line) {
  while (*line == ' ' || *line == '\t')
    line++;
  return isdigit((unsigned char)*line) || *line == '-' || *line == '+' ||
         *line == '.';
}

/* Whether line has a comma between two digits (3,217). */
static int digit_comma(const char *line) {
  const char *p;
  for (p = strchr(line, ','); p != NULL; p = strchr(p + 1, ','))
    if (p > line && isdigit((unsigned char)p[-1]) &&
        isdigit((unsigned char)p[1]))
      return 1;
  return 0;
}

/* A comma between two digits in a line that also has blanks or tabs
 * between its fields: decimal commas, as a spreadsheet in some languages
 * writes them. */
static int decimal_comma(const char *line) {
  return strpbrk(line, " \t") != NULL && digit_comma(line);
}

/* text with each tab written as <tab>, to quote a field readably. */
static void readable(const char *text, char *out, size_t cap) {
  size_t n = 0;
  for (; *text != '\0' && n + 6 < cap; text++) {
    if (*text == '\t') {
      memcpy(out + n, "<tab>", 5);
      n += 5;
    } else {
      out[n++] = *text;
    }
  }
  out[n] = '\0';
}

/* The numbers of columns col_x, col_f (from 1) of one point line (of at
 * most max_cols columns, if > 0); 0, or -1 with the reason in err.
 * commas: the file has decimal commas on an earlier line (a cell that is
 * no number is then told how they are read, as it is when the line has
 * one). */
static int point_of(const char *line, int col_x, int col_f, int max_cols,
                    int commas, double *vx, double *vf, char *err,
                    size_t errlen) {
  const char *start[64];
  size_t len[64], n = split_fields(line, start, len, 64);
  int need = col_x > col_f ? col_x : col_f, j;
  int decimal;
  char tok[64];
  separators(line, &decimal);
  if (n < (size_t)need) {
    snprintf(err, errlen, "%zu column%s, column %d is needed (columns are "
             "separated by commas, semicolons, tabs or blanks)", n, n == 1 ? "" : "s",
             need);
    return -1;
  }
  /* empty cells at the end of the line (a spreadsheet's "0,0,") are no
   * columns */
  while (n > 0 && strspn(start[n - 1], " \t") >= len[n - 1])
    n--;
  if (max_cols > 0 && n > (size_t)max_cols) {
    char cut[64], whole[160];
    size_t end = strcspn(line, "\r\n");
    snprintf(cut, sizeof cut, "%.*s", (int)(end < 60 ? end : 60), line);
    readable(cut, whole, sizeof whole);
    snprintf(err, errlen, "%zu columns in the line '%.100s%s', where a "
             "point has %d (the columns of the header): remove the others, "
             "which would not be read, or make the line a comment (# at its "
             "start)", n, whole, end > 60 ? "..." : "", max_cols);
    return -1;
  }
  for (j = 0; j < 2; j++) {
    int col = j == 0 ? col_x : col_f;
    const char *field = start[col - 1], *why;
    char comma[64];
    size_t k, l = len[col - 1];
    if (decimal && l < sizeof comma) {
      /* decimal commas in a ';'- or tab-separated file: 0,01 is 0.01 */
      for (k = 0; k < l; k++)
        comma[k] = field[k] == ',' ? '.' : field[k];
      field = comma;
    }
    why = number_of(field, l, tok, sizeof tok, j == 0 ? vx : vf);
    if (why != NULL) {
      char shown[96], whole[160];
      size_t end = strcspn(line, "\r\n");
      snprintf(comma, sizeof comma, "%.*s", (int)(end < 60 ? end : 60),
               line);
      readable(tok, shown, sizeof shown);
      readable(comma, whole, sizeof whole);
      snprintf(err, errlen, "column %d ('%.90s') of the line '%.100s%s': "
               "%s%s", col, shown, whole, end > 60 ? "..." : "", why,
               decimal && (commas || digit_comma(line))
               ? "; the file's decimal commas are read as such (3,217 is "
               "3.217): give that cell a number, or make the line a "
               "comment (# at its start)"
               : decimal_comma(line) ? " (the numbers seem to have decimal "
               "commas, as 3,217: write decimal points, 3.217; columns are "
               "separated by commas, tabs or blanks, or by semicolons or tabs "
               "with decimal commas)"
               : ": give that cell a number, or make the line a comment (# "
                 "at its start)");
      return -1;
    }
  }
  return 0;
}

/* The kinds of decimal separator of the cells col_x, col_f of a point
 * line whose commas are decimal commas (a ';'- or tab-separated file):
 * bit 1 a cell with a decimal point (copied to point, its column to
 * col[0]), bit 2 a cell with a decimal comma (copied to comma, its column
 * to col[1]); 0 for other lines. */
static int decimal_kinds(const char *line, int col_x, int col_f,
                         char *point, char *comma, size_t cap, int col[2]) {
  const char *start[64];
  size_t len[64], n = split_fields(line, start, len, 64);
  int decimal, kinds = 0, j;
  separators(line, &decimal);
  for (j = 0; decimal && j < 2; j++) {
    size_t c = (size_t)(j == 0 ? col_x : col_f) - 1, l;
    const char *cell;
    if (c >= n)
      continue;
    cell = start[c] + strspn(start[c], " \t");
    l = len[c] - (size_t)(cell - start[c]);
    while (l > 0 && isspace((unsigned char)cell[l - 1]))
      l--;
    if (memchr(cell, '.', l) != NULL && !(kinds & 1)) {
      snprintf(point, cap, "%.*s", (int)l, cell);
      col[0] = (int)c + 1;
      kinds |= 1;
    }
    if (memchr(cell, ',', l) != NULL && !(kinds & 2)) {
      snprintf(comma, cap, "%.*s", (int)l, cell);
      col[1] = (int)c + 1;
      kinds |= 2;
    }
  }
  return kinds;
}

/* The lines of a table file with a kind of decimal separator: how many,
 * and the first (its number, the cell, its column and the whole line,
 * cut). */
typedef struct {
  int count, line, col;
  char cell[32], whole[160];
} separator_use;

static void note_use(separator_use *u, int lineno, const char *cell,
                     int col, const char *line) {
  char cut[64];
  size_t end = strcspn(line, "\r\n");
  if (u->count++ > 0)
    return;
  u->line = lineno;
  u->col = col;
  snprintf(u->cell, sizeof u->cell, "%s", cell);
  snprintf(cut, sizeof cut, "%.*s%s", (int)(end < 56 ? end : 56), line,
           end > 56 ? "..." : "");
  readable(cut, u->whole, sizeof u->whole);
}

/* A file of decimal commas with a cell of a decimal point, or the other
 * way round: the fewer named, with one of the others. 0, or -1 with
 * "FILE, line L: ..." in err. */
static int mixed_separators(const char *path, const separator_use *point,
                            const separator_use *comma, char *err,
                            size_t errlen) {
  int odd_point = point->count <= comma->count;
  const separator_use *odd = odd_point ? point : comma;
  const separator_use *usual = odd_point ? comma : point;
  char fixed[32];
  size_t k;
  if (point->count == 0 || comma->count == 0)
    return 0;
  for (k = 0; odd->cell[k] != '\0'; k++)
    fixed[k] = odd->cell[k] == '.' ? ',' : odd->cell[k] == ',' ? '.'
                                                             : odd->cell[k];
  fixed[k] = '\0';
  snprintf(err, errlen, "%s, line %d: column %d ('%s') of the line '%s' has a "
           "decimal %s, and the file's other numbers have decimal %ss (line "
           "%d: '%s'): a %s there is ambiguous (in some languages 1%s234 is "
           "1234): write %s, with a decimal %s as the others", path,
           odd->line, odd->col,
           odd->cell, odd->whole, odd_point ? "point" : "comma",
           odd_point ? "comma" : "point", usual->line, usual->whole,
           odd_point ? "point" : "comma", odd_point ? "." : ",", fixed,
           odd_point ? "comma" : "point");
  return -1;
}

int line_is_blank(const char *line) {
  return line[strspn(line, ",; \t\r\n")] == '\0';
}

/* A line that is no point after the table's points, as quoted. */
static void no_point(const char *path, int lineno, const char *text,
                     const char *follow, char *err, size_t errlen) {
  snprintf(err, errlen, "%s, line %d: the line '%s' is no point (it does "
           "not start with a number)%s: make it a comment line (# at its "
           "start), or delete it", path, lineno, text, follow);
}

/* profile_file_read and profile_table_read: footer NULL refuses lines
 * after the last point that are no points. */
static int read_points(const char *path, int col_x, int col_f, int max_cols,
                       number_list *x, number_list *f, number_list *lines,
                       table_footer *footer, char *err, size_t errlen) {
  FILE *fp = fopen(path, "r");
  char line[CSV_LINE], why[512];
  int lineno = 0, rc = 0, commas = 0;
  table_footer after = {0}; /* lines after the last point so far that are
                               no points */
  separator_use point = {0}, comma = {0};
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  if (utf16_byte_order_mark(fp)) {
    snprintf(err, errlen, "%s: " UTF16_TEXT, path);
    fclose(fp);
    return -1;
  }
  if (file_looks_binary(fp)) {
    snprintf(err, errlen, "%s: not a text file (a table of points is text: "
             "x and f in columns separated by commas, tabs or blanks, one "
             "point a line; export the profilometer's trace as text or CSV)",
             path);
    fclose(fp);
    return -1;
  }
  skip_byte_order_mark(fp);
  while (rc == 0 && fgets(line, sizeof line, fp) != NULL) {
    const char *p = line;
    double vx = 0, vf = 0;
    size_t len = strlen(line);
    char cell_point[32], cell_comma[32];
    int kinds, col[2] = {0, 0};
    lineno++;
    if (len + 1 == sizeof line && line[len - 1] != '\n') {
      snprintf(err, errlen, "%s, line %d: longer than %d characters", path,
               lineno, CSV_LINE - 2);
      rc = -1;
      break;
    }
    while (isspace((unsigned char)*p))
      p++;
    if (line_is_blank(p) || *p == '#' || (x->n == 0 && !starts_numeric(p)))
      continue; /* blank, comment or header */
    if (!starts_numeric(p)) { /* a footer, if no point follows */
      if (after.first == 0) {
        char cut[64];
        size_t end = strcspn(p, "\r\n");
        snprintf(cut, sizeof cut, "%.*s%s", (int)(end < 40 ? end : 40), p,
                 end > 40 ? "..." : "");
        readable(cut, after.text, sizeof after.text);
        after.first = lineno;
      }
      after.last = lineno;
      continue;
    }
    if (after.first > 0) {
      snprintf(why, sizeof why, ", and points follow it (line %d is one)",
               lineno);
      no_point(path, after.first, after.text, why, err, errlen);
      rc = -1;
    } else if (point_of(p, col_x, col_f, max_cols, commas, &vx, &vf, why,
                        sizeof why) != 0) {
      snprintf(err, errlen, "%s, line %d: %s", path, lineno, why);
      rc = -1;
    } else if (push(x, vx) != 0 || push(f, vf) != 0 ||
               push(lines, (double)lineno) != 0) {
      snprintf(err, errlen, "out of memory");
      rc = -1;
    }
    if (rc != 0)
      break;
    kinds = decimal_kinds(p, col_x, col_f, cell_point, cell_comma,
                          sizeof cell_point, col);
    if (kinds & 1)
      note_use(&point, lineno, cell_point, col[0], p);
    if (kinds & 2)
      note_use(&comma, lineno, cell_comma, col[1], p);
    if (digit_comma(p)) {
      int decimal;
      separators(p, &decimal);
      commas = commas || decimal;
    }
  }
  if (rc == 0 && ferror(fp)) {
    snprintf(err, errlen, "%s: read error: %s", path, strerror(errno));
    rc = -1;
  }
  if (rc == 0 && mixed_separators(path, &point, &comma, err, errlen) != 0)
    rc = -1;
  if (rc == 0 && after.first > 0 && footer == NULL) {
    no_point(path, after.first, after.text, "", err, errlen);
    rc = -1;
  }
  if (footer != NULL)
    *footer = after;
  fclose(fp);
  return rc;
}

int profile_file_read(const char *path, int col_x, int col_f, int max_cols,
                      number_list *x, number_list *f, number_list *lines,
                      char *err, size_t errlen) {
  return read_points(path, col_x, col_f, max_cols, x, f, lines, NULL, err,
                     errlen);
}

int profile_table_read(const char *path, int col_x, int col_f,
                       number_list *x, number_list *f, number_list *lines,
                       table_footer *footer, char *err, size_t errlen) {
  return read_points(path, col_x, col_f, 0, x, f, lines, footer, err,
                     errlen);
}

int file_looks_binary(FILE *fp) {
  char buf[4096];
  size_t n = fread(buf, 1, sizeof buf, fp);
  rewind(fp);
  return memchr(buf, '\0', n) != NULL;
}

void number_list_free(number_list *l) {
  free(l->v);
  memset(l, 0, sizeof *l);
}
