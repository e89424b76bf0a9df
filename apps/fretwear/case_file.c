/*
 * Case-file reader: libinih calls on_entry for every "key = value"; the
 * values are checked as they come and kept until the end of the file, when
 * the unit system is known and they go into an fw_params.
 */
#include "case_file.h"
#include "byte_order_mark.h"
#include "decimal_comma.h"
#include "indented_key.h"
#include "keys.h"
#include "number_format.h"
#include "profile_fix.h"
#include "smooth_advice.h"
#include "table_hint.h"
#include "unit_suffix.h"
#include "profile_input.h"
#include "table_length.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <ini.h>

/* Number of nodes when [solver] nodes is not given (the library's default). */
#define DEFAULT_NODES 200

/* Most entries logspace(...) may give. */
#define MAX_LOGSPACE 10000

/* Keys that go into the fw_params, named by fw_param_name. Which unit system
 * a key belongs to, and its bounds, are checked by fw_params_set. */
typedef struct {
  const char *section;
  fw_param key;
} param_spec;

static const param_spec PARAMS[] = {
    {"case", FW_P_BAR},   {"case", FW_Q_BAR},     {"case", FW_KW_BAR},
    {"case", FW_D_BAR},   {"case", FW_KAPPA_BAR}, {"case", FW_KT_BAR},
    {"case", FW_GAMMA},   {"case", FW_MU},        {"case", FW_E},
    {"case", FW_NU},      {"case", FW_R},         {"case", FW_D},
    {"case", FW_P},       {"case", FW_Q_STAR},    {"case", FW_KW},
    {"case", FW_KAPPA},   {"case", FW_KT},        {"solver", FW_NODES},
    {"solver", FW_RTOL},  {"solver", FW_ATOL},
};
#define N_PARAMS (sizeof PARAMS / sizeof PARAMS[0])

/* A parameter value read, waiting for the unit system. */
typedef struct {
  const param_spec *spec;
  double value;
  int line;
  char text[64]; /* the value as written, for messages (may be cut) */
} pending_value;

typedef struct parser parser;

/* Keys handled by the CLI itself. */
typedef struct {
  const char *section;
  const char *name;
  int (*set)(parser *ps, const char *value);
} option_spec;

struct parser {
  FILE *fp;
  int line;     /* line just read */
  int indented; /* it starts with a blank: it may continue a list */
  int keys_in_section; /* entries since the last [section] line */
  char last_name[32];  /* the key of the last entry */
  int entries;  /* key = value lines seen */
  int sections; /* [section] lines seen */
  int known_line; /* the line of the first [case], [solver], [profile] or
                     [fatigue]; 0: none */
  int report_line; /* last line of the report list (0: none yet) */
  case_file *cf;
  pending_value values[N_PARAMS];
  size_t n_values;
  unsigned options_seen; /* bit i: OPTIONS[i] given */
  int fail_line;         /* 0 while no problem */
  char *err;
  size_t errlen;
  const char *path;      /* the case file (tables are relative to it) */
  /* [profile]: profile = table, its CSV file or inline lists x, f */
  int profile_table;
  char table[1024];
  int table_line, x_line, f_line, last_list_line;
  int columns_line, x_unit_line, f_unit_line;
  int symmetrize_line, monotone_line; /* and their values, yes: 1 */
  int symmetrize, monotone;
  int smooth_line;
  double smooth; /* the filter's cutoff in the unit of x (0: none) */
  int col_x, col_f;       /* 1-based columns of the table file */
  double x_scale, f_scale; /* to metres (x_unit, f_unit) */
  number_list plines;     /* the file line of each point of the table */
  number_list px, pf;
  const char *last_list; /* "x" or "f": an indented line continues it */
};

/* Record the first problem, "line L: ...". Returns 0 (inih's "error"). */
static int fail(parser *ps, const char *fmt, ...) {
  va_list ap;
  int n;
  if (ps->fail_line != 0)
    return 0;
  ps->fail_line = ps->line;
  n = snprintf(ps->err, ps->errlen, "line %d: ", ps->line);
  va_start(ap, fmt);
  if (n >= 0 && (size_t)n < ps->errlen)
    vsnprintf(ps->err + n, ps->errlen - (size_t)n, fmt, ap);
  va_end(ap);
  return 0;
}

/* strtod of a whole string; NULL on success, else what is wrong. */
static const char *parse_number(const char *text, double *out) {
  char *end;
  double v;
  errno = 0;
  v = strtod(text, &end);
  if (end == text || *end != '\0')
    return "not a number";
  if (!isfinite(v))
    return "not a finite number";
  if (errno == ERANGE)
    return "out of the range of a double";
  *out = v;
  return NULL;
}

/* An unknown key of section, with the known key it is nearest to (a typo,
 * or a key in the wrong case) and the list of the keys (more: "" or
 * "its keys: ..."). */
static int unknown_key(parser *ps, const char *section, const char *name,
                       const char *more) {
  int case_only;
  const char *near = key_nearest(section, name, &case_only);
  if (near == NULL)
    return more[0] != '\0'
               ? fail(ps, "unknown key '%s' in [%s] (%s)", name, section, more)
               : fail(ps, "unknown key '%s' in [%s]", name, section);
  return fail(ps, "unknown key '%s' in [%s] (%s %s?%s%s)", name, section,
              case_only ? "keys are case-sensitive: did you mean"
                        : "did you mean",
              near, more[0] != '\0' ? " " : "", more);
}

/* ------------------------------------------------------------ options */

static const char *number_hint(const parser *ps, const char *name,
                               const char *value, char *hint, size_t cap);

static int set_profile(parser *ps, const char *value) {
  if (strcasecmp(value, "table") == 0)
    ps->profile_table = 1;
  else if (strcasecmp(value, "flat_rounded") != 0)
    return fail(ps, "profile = '%s': expected flat_rounded or table", value);
  return 1;
}

/* [profile] table = FILE, or x = ..., f = ... (comma-separated, continued
 * on indented lines, which inih hands over as the same key again). */
/* Whether value is um written with a micro sign (U+00B5) or a Greek mu
 * (U+03BC) in UTF-8: µm. */
static int micrometres(const char *value) {
  return (strncmp(value, "\xC2\xB5", 2) == 0 ||
          strncmp(value, "\xCE\xBC", 2) == 0) &&
         strcasecmp(value + 2, "m") == 0;
}

/* x_unit, f_unit = m, mm or um (or µm): the factor to metres. */
static int set_length_unit(parser *ps, const char *name, const char *value,
                           double *scale) {
  if (strcasecmp(value, "m") == 0)
    *scale = 1.0;
  else if (strcasecmp(value, "mm") == 0)
    *scale = 1e-3;
  else if (strcasecmp(value, "um") == 0 || micrometres(value))
    *scale = 1e-6;
  else
    return fail(ps, "%s = '%s': expected m, mm or um", name, value);
  return 1;
}

/* columns = X, F: the columns of x and f in the table file, from 1. */
static int set_columns(parser *ps, const char *value) {
  int cx, cf, used;
  if (sscanf(value, " %d , %d %n", &cx, &cf, &used) != 2 ||
      value[used] != '\0' || cx < 1 || cf < 1 || cx == cf)
    return fail(ps, "columns = '%s': expected two different column numbers "
                "counted from 1, e.g. columns = 1, 2", value);
  ps->col_x = cx;
  ps->col_f = cf;
  return 1;
}

/* symmetrize, monotone = yes or no. */
static int set_yes_no(parser *ps, const char *name, const char *value,
                      int *out) {
  if (strcasecmp(value, "yes") == 0)
    *out = 1;
  else if (strcasecmp(value, "no") == 0)
    *out = 0;
  else
    return fail(ps, "%s = '%s': expected yes or no", name, value);
  return 1;
}

static int set_positive(parser *ps, const char *name, const char *value,
                        double *out);

/* The keys of [profile] given once each: columns, x_unit, f_unit,
 * symmetrize, smooth, monotone. */
static int handle_profile_option(parser *ps, const char *name,
                                 const char *value, int *line) {
  if (*line != 0)
    return fail(ps, "%s given twice (first on line %d)", name, *line);
  *line = ps->line;
  if (strcmp(name, "columns") == 0)
    return set_columns(ps, value);
  if (strcmp(name, "symmetrize") == 0)
    return set_yes_no(ps, name, value, &ps->symmetrize);
  if (strcmp(name, "monotone") == 0)
    return set_yes_no(ps, name, value, &ps->monotone);
  if (strcmp(name, "smooth") == 0)
    return set_positive(ps, name, value, &ps->smooth);
  return set_length_unit(ps, name, value,
                         name[0] == 'x' ? &ps->x_scale : &ps->f_scale);
}

static int handle_profile(parser *ps, const char *name, const char *value) {
  char why[CLI_ERR_LEN];
  if (strcmp(name, "columns") == 0)
    return handle_profile_option(ps, name, value, &ps->columns_line);
  if (strcmp(name, "x_unit") == 0)
    return handle_profile_option(ps, name, value, &ps->x_unit_line);
  if (strcmp(name, "f_unit") == 0)
    return handle_profile_option(ps, name, value, &ps->f_unit_line);
  if (strcmp(name, "symmetrize") == 0)
    return handle_profile_option(ps, name, value, &ps->symmetrize_line);
  if (strcmp(name, "monotone") == 0)
    return handle_profile_option(ps, name, value, &ps->monotone_line);
  if (strcmp(name, "smooth") == 0)
    return handle_profile_option(ps, name, value, &ps->smooth_line);
  int *line = strcmp(name, "table") == 0 ? &ps->table_line
              : strcmp(name, "x") == 0   ? &ps->x_line
              : strcmp(name, "f") == 0   ? &ps->f_line
                                         : NULL;
  if (line == NULL)
    return unknown_key(ps, "profile", name, "");
  int continued = ps->last_list != NULL && strcmp(name, ps->last_list) == 0 &&
                  ps->line == ps->last_list_line + 1;
  if (*line != 0 && !continued)
    return fail(ps, "%s given twice (first on line %d)", name, *line);
  if (*line == 0)
    *line = ps->line;
  if (line == &ps->table_line) {
    if (strlen(value) >= sizeof ps->table)
      return fail(ps, "table = '%s': path too long", value);
    strcpy(ps->table, value);
    return 1;
  }
  if (number_list_append(line == &ps->x_line ? &ps->px : &ps->pf, value, why,
                         sizeof why) != 0)
    return fail(ps, "%s: %s", name, why);
  ps->last_list = line == &ps->x_line ? "x" : "f";
  ps->last_list_line = ps->line;
  return 1;
}

static int set_units(parser *ps, const char *value) {
  if (strcasecmp(value, "dimensionless") == 0)
    ps->cf->units = FW_UNITS_DIMENSIONLESS;
  else if (strcasecmp(value, "si") == 0)
    ps->cf->units = FW_UNITS_SI;
  else
    return fail(ps, "units = '%s': expected dimensionless or si", value);
  return 1;
}

/* A positive finite number (dN_ratio, dN_max). */
static int set_positive(parser *ps, const char *name, const char *value,
                        double *out) {
  const char *why = parse_number(value, out);
  char hint[256];
  if (why != NULL)
    return fail(ps, "%s = '%s': %s%s", name, value, why,
                number_hint(ps, name, value, hint, sizeof hint));
  if (*out <= 0.0)
    return fail(ps, "%s = %s: must be > 0", name, value);
  return 1;
}

static int set_dN_ratio(parser *ps, const char *value) {
  return set_positive(ps, "dN_ratio", value, &ps->cf->dN_ratio);
}

static int set_dN_max(parser *ps, const char *value) {
  return set_positive(ps, "dN_max", value, &ps->cf->dN_max);
}

/* nodes = auto: the relative mesh error of a(N) and W(N) to choose n for;
 * the check that nodes = auto goes with it is in finish. */
static int set_mesh_tol(parser *ps, const char *value) {
  if (!set_positive(ps, "mesh_tol", value, &ps->cf->mesh_tol))
    return 0;
  if (ps->cf->mesh_tol >= 1.0)
    return fail(ps, "mesh_tol = %s: must be < 1 (a relative error; 1e-3 is "
                "0.1 %%)", value);
  return 1;
}

/* The time scheme of the blocks: bdf2 (the default here: L-stable, so the
 * growing blocks never ring) or trapezoid (the paper's rule (6.3)). */
static int set_scheme(parser *ps, const char *value) {
  if (strcasecmp(value, "bdf2") == 0)
    ps->cf->scheme = FW_SCHEME_BDF2;
  else if (strcasecmp(value, "trapezoid") == 0)
    ps->cf->scheme = FW_SCHEME_TRAPEZOID;
  else
    return fail(ps, "scheme = '%s': expected bdf2 or trapezoid", value);
  return 1;
}

/* How the blocks are chosen: adaptive (the default: fw_advance, local error
 * control against rtol, atol) or growing (dN = max(1, dN_ratio N)). */
static int set_stepping(parser *ps, const char *value) {
  if (strcasecmp(value, "adaptive") == 0)
    ps->cf->adaptive = 1;
  else if (strcasecmp(value, "growing") == 0)
    ps->cf->adaptive = 0;
  else
    return fail(ps, "stepping = '%s': expected adaptive or growing", value);
  return 1;
}

/* Whether every report also carries the mesh-error estimate (a companion
 * run on twice the nodes). */
static int set_mesh_error(parser *ps, const char *value) {
  if (strcasecmp(value, "yes") == 0)
    ps->cf->mesh_error = 1;
  else if (strcasecmp(value, "no") == 0)
    ps->cf->mesh_error = 0;
  else
    return fail(ps, "mesh_error = '%s': expected yes or no", value);
  return 1;
}

/* Append N to the report list (ascending whole numbers). */
static int push_report(parser *ps, double v, const char *tok) {
  case_file *cf = ps->cf;
  double *nr;
  if (cf->report_steady || cf->report_inf)
    return fail(ps, "report entry %s: steady and inf come last in the list",
                tok);
  if (v > CASE_MAX_N)
    return fail(ps, "report entry %s: beyond the largest cycle count, "
                "1e15 (for the end of the running-in write steady, for the "
                "asymptotic state inf)", tok);
  if (v <= 0.0 || v != floor(v))
    return fail(ps, "report entry %s: must be a whole number of cycles > 0",
                tok);
  if (cf->n_report > 0 && v <= cf->report[cf->n_report - 1])
    return fail(ps, "report entry %s: the list must be ascending (%.17g "
                "comes before it)", tok, cf->report[cf->n_report - 1]);
  nr = realloc(cf->report, (cf->n_report + 1) * sizeof *nr);
  if (nr == NULL)
    return fail(ps, "out of memory");
  cf->report = nr;
  cf->report[cf->n_report++] = v;
  return 1;
}

/* logspace(FROM, TO, COUNT): COUNT cycle counts from FROM to TO, evenly
 * spaced in log N, each rounded to a whole number. */
static int add_logspace(parser *ps, const char *tok) {
  double from, to, count, lf, lt;
  char num[3][64];
  const char *why = NULL;
  int used = 0, k;
  if (sscanf(tok, "logspace ( %63[^, ] , %63[^, ] , %63[^) ] ) %n", num[0],
             num[1], num[2], &used) != 3 || tok[used] != '\0')
    return fail(ps, "report entry '%s': expected logspace(FROM, TO, COUNT)",
                tok);
  if ((why = parse_number(num[0], &from)) != NULL ||
      (why = parse_number(num[1], &to)) != NULL ||
      (why = parse_number(num[2], &count)) != NULL)
    return fail(ps, "report entry '%s': %s", tok, why);
  if (!(from >= 1.0) || !(to > from) || count != floor(count) ||
      count < 2 || count > MAX_LOGSPACE)
    return fail(ps, "report entry '%s': needs 1 <= FROM < TO and a whole "
                "COUNT from 2 to %d", tok, MAX_LOGSPACE);
  lf = log10(from);
  lt = log10(to);
  for (k = 0; k < (int)count; k++) {
    double v = k == 0 ? from
               : k == (int)count - 1
                   ? to
                   : pow(10.0, lf + (lt - lf) * k / (count - 1.0));
    double r = floor(v + 0.5);
    if (ps->cf->n_report > 0 && r <= ps->cf->report[ps->cf->n_report - 1])
      return fail(ps, "report entry '%s': entries %d and %d both round to "
                  "%.17g cycles; give fewer entries or a wider range", tok,
                  k, k + 1, r);
    if (!push_report(ps, r, tok))
      return 0;
  }
  return 1;
}

/* One entry of the report list, already cut out and trimmed: a cycle
 * count, logspace(...), steady or inf. */
static int add_report(parser *ps, const char *tok) {
  case_file *cf = ps->cf;
  double v;
  const char *why;
  if (strcasecmp(tok, "steady") == 0) {
    if (cf->report_steady)
      return fail(ps, "report entry steady: given twice");
    if (cf->report_inf)
      return fail(ps, "report entry steady: after inf; the order is "
                  "steady, inf (write steady, inf)");
    cf->report_steady = 1;
    return 1;
  }
  if (strcasecmp(tok, "inf") == 0) {
    if (cf->report_inf)
      return fail(ps, "report entry inf: given twice");
    cf->report_inf = 1;
    return 1;
  }
  if (strncasecmp(tok, "logspace", 8) == 0)
    return add_logspace(ps, tok);
  why = parse_number(tok, &v);
  if (why != NULL)
    return fail(ps, "report entry '%s': %s (expected a cycle count, "
                "logspace(FROM, TO, COUNT), steady or inf)", tok, why);
  return push_report(ps, v, tok);
}

/* Cut the entry [p, p + len) of a list into tok without surrounding blanks;
 * 0 if it is empty or does not fit. */
static int cut_entry(const char *p, size_t len, char *tok, size_t cap) {
  while (len > 0 && isspace((unsigned char)*p)) {
    p++;
    len--;
  }
  while (len > 0 && isspace((unsigned char)p[len - 1]))
    len--;
  if (len == 0 || len >= cap)
    return 0;
  memcpy(tok, p, len);
  tok[len] = '\0';
  return 1;
}

/* Length of the entry at p: up to the next comma outside parentheses. */
static size_t entry_length(const char *p) {
  size_t len = 0;
  int depth = 0;
  for (; p[len] != '\0' && (depth > 0 || p[len] != ','); len++)
    depth += (p[len] == '(') - (p[len] == ')');
  return len;
}

/* "1e3, 1e4, ...": comma-separated, blanks allowed around entries; a
 * trailing comma is allowed (the list goes on on the next, indented,
 * line). */
static int set_report(parser *ps, const char *value) {
  const char *p;
  ps->report_line = ps->line;
  for (p = value;; p++) {
    char tok[128];
    size_t len = entry_length(p);
    if (!cut_entry(p, len, tok, sizeof tok)) {
      if (p[len] == '\0' && p != value && p[-1] == ',')
        return 1; /* a trailing comma */
      return fail(ps, "report = '%s': empty or overlong entry (an entry "
                  "is a cycle count, logspace(FROM, TO, COUNT), steady or "
                  "inf: report = 1e3, 1e4, 1e5, steady)", value);
    }
    if (!add_report(ps, tok))
      return 0;
    p += len;
    if (*p == '\0')
      return 1;
  }
}

static const option_spec OPTIONS[] = {
    {"case", "profile", set_profile},   {"case", "units", set_units},
    {"solver", "report", set_report},   {"solver", "dN_ratio", set_dN_ratio},
    {"solver", "dN_max", set_dN_max},   {"solver", "scheme", set_scheme},
    {"solver", "stepping", set_stepping},
    {"solver", "mesh_error", set_mesh_error},
    {"solver", "mesh_tol", set_mesh_tol},
};
#define N_OPTIONS (sizeof OPTIONS / sizeof OPTIONS[0])

/* ------------------------------------------------------------ entries */

static int handle_option(parser *ps, size_t i, const char *value) {
  if (OPTIONS[i].set == set_report && ps->indented &&
      ps->report_line == ps->line - 1)
    return set_report(ps, value); /* a continuation line */
  if (ps->options_seen & (1u << i))
    return fail(ps, "%s given twice", OPTIONS[i].name);
  ps->options_seen |= 1u << i;
  return OPTIONS[i].set(ps, value);
}

/* The SI unit of a key, "" if it has none (or the case is dimensionless). */
static const char *unit_hint(const parser *ps, const char *name) {
  const char *unit = key_unit(name, KEY_SI);
  if (ps->cf->units != FW_UNITS_SI || unit[0] == '\0' ||
      strcmp(unit, "-") == 0)
    return "";
  return unit;
}

/* The hint after a value that is not a number: the decimal point for a
 * decimal comma; for keys with a unit, the unit to leave out and how a
 * comment starts. */
static const char *number_hint(const parser *ps, const char *name,
                               const char *value, char *hint, size_t cap) {
  const char *unit = unit_hint(ps, name);
  if (decimal_comma_hint(value, hint, cap))
    return hint;
  char fix[128];
  if (unit[0] != '\0' && unit_suffix_fix(name, value, unit, fix, sizeof fix))
    snprintf(hint, cap, " (write the number alone, in %s: %s)", unit, fix);
  else if (unit[0] != '\0')
    snprintf(hint, cap, " (write the number alone, in %s; a comment "
             "after it starts with ' ;')", unit);
  else
    hint[0] = '\0';
  return hint;
}

static int handle_param(parser *ps, const param_spec *spec,
                        const char *value) {
  const char *name = fw_param_name(spec->key);
  char hint[256];
  pending_value *pv;
  const char *why;
  size_t i;
  for (i = 0; i < ps->n_values; i++)
    if (ps->values[i].spec == spec)
      return fail(ps, "%s given twice (first on line %d)", name,
                  ps->values[i].line);
  pv = &ps->values[ps->n_values];
  why = parse_number(value, &pv->value);
  if (why != NULL)
    return fail(ps, "%s = '%s': %s%s", name, value, why,
                number_hint(ps, name, value, hint, sizeof hint));
  pv->spec = spec;
  pv->line = ps->line;
  snprintf(pv->text, sizeof pv->text, "%s", value);
  ps->n_values++;
  return 1;
}

/* The parameter key named name in section, or NULL. */
static const param_spec *find_param(const char *section, const char *name) {
  size_t i;
  for (i = 0; i < N_PARAMS; i++) {
    const char *pname = fw_param_name(PARAMS[i].key);
    if (pname != NULL && strcmp(section, PARAMS[i].section) == 0 &&
        strcmp(name, pname) == 0)
      return &PARAMS[i];
  }
  return NULL;
}

/* The keys of [fatigue], read by fretwear stress and fatigue. */
static int is_fatigue_key(const char *name) {
  static const char *const keys[] = {"nu", "k_findley", "k_fs", "sigma_y",
                                     "L"};
  for (size_t i = 0; i < sizeof keys / sizeof *keys; i++)
    if (strcmp(name, keys[i]) == 0)
      return 1;
  return 0;
}

/* A section header line "[name]" naming no section of a case file (also
 * an empty one, of which inih says nothing): refused on its own line. */
static void check_section(parser *ps, const char *line) {
  static const char *const known[] = {"case", "solver", "profile",
                                      "fatigue"};
  char name[64];
  int lower = 1;
  while (*line == ' ' || *line == '\t')
    line++;
  if (sscanf(line, "[%63[^]]]", name) != 1)
    return;
  ps->sections++;
  for (size_t i = 0; i < sizeof known / sizeof *known; i++) {
    if (strcmp(name, known[i]) == 0) {
      if (ps->known_line == 0)
        ps->known_line = ps->line;
      return;
    }
    if (strcasecmp(name, known[i]) == 0)
      lower = 0;
  }
  if (!lower && ps->known_line == 0)
    ps->known_line = ps->line; /* [Case]: a case file's section all the same */
  fail(ps, "unknown section [%s]%s", name,
       lower ? " (the sections are [case], [solver], [profile] and "
               "[fatigue])"
             : " (section names are lower case)");
}

/* The first line of every key, for messages after the file is read. */
static void note_key_line(parser *ps, const char *section, const char *name) {
  case_file *cf = ps->cf;
  if (case_file_key_line(cf, section, name) != 0 ||
      cf->n_key_lines == CASE_MAX_KEYS)
    return;
  case_key_line *k = &cf->key_lines[cf->n_key_lines++];
  snprintf(k->section, sizeof k->section, "%s", section);
  snprintf(k->name, sizeof k->name, "%s", name);
  k->line = ps->line;
}

static int entry(parser *ps, const char *section, const char *name,
                 const char *value);

/* Every entry; a refused value with '#' or ';' in it (a comment that did
 * not start with ' ;') gets the hint on comments, whatever the key. */
static int on_entry(void *user, const char *section, const char *name,
                    const char *value) {
  parser *ps = user;
  char key[32];
  int before = ps->fail_line, rc;
  char line[512];
  if (ps->indented && ps->keys_in_section > 0) { /* inih: a continuation */
    const char *v;
    value = indented_uncomment(value, line, sizeof line);
    if (indented_key_split(value, key, sizeof key, &v)) {
      name = key; /* a key line written indented */
      value = v;
    } else if (strcmp(ps->last_name, "report") != 0 &&
               strcmp(ps->last_name, "x") != 0 &&
               strcmp(ps->last_name, "f") != 0) {
      if (before == 0)
        fail(ps, "'%s' is indented, so it is read as the continuation of "
             "%s on the line before, which takes one value: remove the "
             "indentation (only report and [profile] x and f go on over "
             "indented lines)", value, ps->last_name);
      return 1;
    } else {
      snprintf(key, sizeof key, "%s", ps->last_name);
      name = key; /* inih names the section's first key */
    }
  }
  ps->keys_in_section++;
  snprintf(ps->last_name, sizeof ps->last_name, "%s", name);
  rc = entry(ps, section, name, value);
  size_t n = strlen(ps->err);
  char hint[128];
  if (before == 0 && ps->fail_line != 0 && strstr(ps->err, "not a") != NULL &&
      strstr(ps->err, "decimal separator") == NULL &&
      decimal_comma_hint(value, hint, sizeof hint) &&
      n + strlen(hint) < ps->errlen) {
    snprintf(ps->err + n, ps->errlen - n, "%s", hint);
    return rc;
  }
  if (before == 0 && ps->fail_line != 0 && strpbrk(value, "#;") != NULL &&
      strstr(ps->err, "a comment after") == NULL && n + 1 < ps->errlen)
    snprintf(ps->err + n, ps->errlen - n, " (a comment after a value "
             "starts with ' ;', a blank and a semicolon: write the value "
             "alone)");
  return rc;
}

static int entry(parser *ps, const char *section, const char *name,
                 const char *value) {
  const param_spec *spec;
  size_t i;
  if (ps->fail_line != 0)
    return 1; /* only the first problem is reported */
  ps->entries++;
  int first = case_file_key_line(ps->cf, section, name);
  note_key_line(ps, section, name);
  if (strcmp(section, "profile") == 0)
    return handle_profile(ps, name, value);
  if (strcmp(section, "fatigue") == 0) { /* values: fatigue_section.c */
    if (!is_fatigue_key(name))
      return unknown_key(ps, "fatigue", name,
                         "its keys: nu, k_findley, k_fs, sigma_y, L");
    return first != 0
               ? fail(ps, "%s given twice (first on line %d)", name, first)
               : 1;
  }
  if (strcmp(section, "case") != 0 && strcmp(section, "solver") != 0)
    return section[0] == '\0'
               ? fail(ps, "key '%s' outside a section", name)
               : fail(ps, "unknown section [%s]", section);
  for (i = 0; i < N_OPTIONS; i++)
    if (strcmp(section, OPTIONS[i].section) == 0 &&
        strcmp(name, OPTIONS[i].name) == 0)
      return handle_option(ps, i, value);
  if (strcmp(section, "solver") == 0 && strcmp(name, "nodes") == 0 &&
      strcasecmp(value, "auto") == 0) {
    ps->cf->nodes_auto = 1;
    return 1;
  }
  spec = find_param(section, name);
  if (spec != NULL)
    return handle_param(ps, spec, value);
  return unknown_key(ps, section, name, "");
}

/* fgets that counts lines and refuses lines longer than inih's buffer. */
static char *read_line(char *str, int num, void *stream) {
  parser *ps = stream;
  size_t len;
  if (fgets(str, num, ps->fp) == NULL)
    return NULL;
  ps->line++;
  ps->indented = str[0] == ' ' || str[0] == '\t';
  if (str[strspn(str, " \t")] == '[')
    ps->keys_in_section = 0; /* inih begins a section: no continuation */
  check_section(ps, str);
  len = strlen(str);
  if (len + 1 == (size_t)num && str[len - 1] != '\n') {
    int ch = getc(ps->fp);
    if (ch != EOF) {
      fail(ps, "line longer than %d characters", num - 2);
      return NULL;
    }
  }
  return str;
}

/* ------------------------------------------------------------ finishing */

/* A key of the other unit system: say which, and the fix. */
static void other_system(parser *ps, const char *name) {
  if (ps->cf->units == FW_UNITS_SI)
    fail(ps, "%s is a key of dimensionless cases, and this case has "
         "units = si: give the SI keys (E, nu, R, d, P, Q_star, mu, Kw), or "
         "remove units = si", name);
  else
    fail(ps, "%s is a key of SI cases, and this case is dimensionless%s: "
         "add units = si to [case] (or give the dimensionless keys P_bar, "
         "Q_bar, Kw_bar, d_bar)", name,
         ps->options_seen & 2u ? "" : " (units is not given)");
}

/* Move the pending values into a new fw_params of the case's units. */
static int build_params(parser *ps) {
  case_file *cf = ps->cf;
  size_t i;
  int st = fw_params_create(cf->units, &cf->prm);
  if (st != FW_OK) {
    snprintf(ps->err, ps->errlen, "%s", fw_strerror(st));
    return -1;
  }
  for (i = 0; i < ps->n_values; i++) {
    const pending_value *pv = &ps->values[i];
    ps->line = pv->line;
    st = fw_params_set(cf->prm, pv->spec->key, pv->value);
    if (st == FW_ERR_UNKNOWN_KEY) {
      other_system(ps, fw_param_name(pv->spec->key));
      return -1;
    }
    cf->inputs[cf->n_inputs].name = fw_param_name(pv->spec->key);
    cf->inputs[cf->n_inputs].value = pv->value;
    cf->inputs[cf->n_inputs].line = pv->line;
    cf->n_inputs++;
    if (st != FW_OK) {
      const char *msg = fw_params_errmsg(cf->prm);
      if (msg[0] != '\0') { /* the library's message names key and value */
        snprintf(ps->err, ps->errlen, "%s", msg);
        case_file_locate(cf, ps->err, ps->errlen);
        if (strncmp(ps->err, "line ", 5) != 0) /* the key's own line */
          fail(ps, "%s", msg);
      } else {
        fail(ps, "%s = %s: %s", fw_param_name(pv->spec->key), pv->text,
             fw_strerror(st));
      }
      return -1;
    }
  }
  return 0;
}

static void scale(number_list *l, double factor) {
  size_t i;
  for (i = 0; i < l->n; i++)
    l->v[i] *= factor;
}

/* The library refused the points: its message, with the file line of the
 * point it names ("point K", counted from 1) when they come from a file. */
/* The name of a length unit of [profile] from its factor to metres ("R"
 * in dimensionless cases). */
static const char *length_unit(const parser *ps, double scale) {
  if (ps->cf->units != FW_UNITS_SI)
    return "R";
  return table_unit_name(scale);
}

/* A length x of the table at full precision (table_length). */
static void x_length(const parser *ps, double x, char *buf, size_t cap) {
  table_length(ps->cf->units == FW_UNITS_SI, x, ps->x_scale, 15, buf,
               cap);
}

/* The library's "point K has f = A, below f = B of point J" (%.4g) with
 * as many digits as show A below B, in the unit of f, into buf; its
 * "point K has x = A, not above x = B of point J" and "point 1 has x = A;
 * the table must start ..." in the unit of x (and m); msg itself if it
 * says something else. */
static const char *decrease_digits(const parser *ps, const char *msg,
                                   char *buf, size_t cap) {
  const char *at = strstr(msg, "point "), *rest;
  const char *fu = length_unit(ps, ps->f_scale);
  unsigned long k, j;
  double a, b;
  int digits = 4, len;
  if (at != NULL &&
      sscanf(at, "point %lu has x = %*g, not above x = %*g of point %lu%n",
             &k, &j, &len) == 2 &&
      k >= 1 && k <= ps->px.n && j >= 1 && j <= ps->px.n) {
    char ta[64], tb[64];
    x_length(ps, ps->px.v[k - 1], ta, sizeof ta);
    x_length(ps, ps->px.v[j - 1], tb, sizeof tb);
    snprintf(buf, cap, "%.*spoint %lu has x = %s, not above x = %s of point "
             "%lu%s", (int)(at - msg), msg, k, ta, tb, j, at + len);
    return buf;
  }
  len = 0;
  if (at != NULL && ps->px.n > 0 &&
      sscanf(at, "point 1 has x = %*g%n", &len) == 0 && len > 0 &&
      strncmp(at + len, "; the table must start", 22) == 0) {
    char ta[64];
    x_length(ps, ps->px.v[0], ta, sizeof ta);
    snprintf(buf, cap, "%.*spoint 1 has x = %s%s", (int)(at - msg), msg, ta,
             at + len);
    return buf;
  }
  if (at == NULL ||
      sscanf(at, "point %lu has f = %*g, below f = %*g of point %lu%n", &k, &j,
             &len) != 2 ||
      k < 1 || k > ps->pf.n || j < 1 || j > ps->pf.n)
    return msg;
  rest = at + len;
  a = ps->pf.v[k - 1] / ps->f_scale;
  b = ps->pf.v[j - 1] / ps->f_scale;
  while (digits < 17) {
    char ta[32], tb[32];
    snprintf(ta, sizeof ta, "%.*g", digits, a);
    snprintf(tb, sizeof tb, "%.*g", digits, b);
    if (strcmp(ta, tb) != 0)
      break;
    digits++;
  }
  snprintf(buf, cap, "%.*spoint %lu has f = %.*g %s, below f = %.*g %s of "
           "point %lu%s", (int)(at - msg), msg, k, digits, a, fu, digits, b,
           fu, j, rest);
  return buf;
}

static void profile_refused(parser *ps) {
  char exact[CLI_ERR_LEN];
  const char *msg = decrease_digits(ps, fw_params_errmsg(ps->cf->prm), exact,
                                    sizeof exact);
  const char *at = strstr(msg, "point ");
  const char *way_out = "";
  char constant[160], noisy[2 * CLI_ERR_LEN];
  unsigned long k = 0;
  size_t n;
  if (strstr(msg, "f is constant") != NULL) {
    snprintf(constant, sizeof constant, "; f does not vary: check columns "
             "in [profile] (column %d of the file was read as f%s)",
             ps->col_f > 0 ? ps->col_f : 2,
             ps->columns_line ? "" : ", columns = 1, 2 by default");
    way_out = ps->table_line ? constant : "";
  } else if (!ps->monotone && strstr(msg, "must not decrease") != NULL) {
    if (ps->smooth > 0)
      way_out = "; these f are the filtered ones of smooth, not the file's: "
                "monotone = yes in [profile] fits the nearest non-decreasing "
                "f after the filter";
    else {
      /* the noise filtered first: monotone alone makes it into steps,
       * which change the contact (W by a few per cent) */
      char advice[CLI_ERR_LEN], unit[16];
      snprintf(unit, sizeof unit, " %s", length_unit(ps, ps->x_scale));
      smooth_advice(ps->cf->table.spacing, NAN, unit, advice,
                    sizeof advice);
      snprintf(noisy, sizeof noisy, "; a measured trace with noise: %s, "
               "with monotone = yes (which alone makes the noise into "
               "steps)", advice);
      way_out = noisy;
    }
  }
  else if (!ps->symmetrize && strstr(msg, "must start at the centre") != NULL)
    way_out = "; a trace across the whole pad: symmetrize = yes in "
              "[profile] folds it about its middle; a half trace from the "
              "pad's centre: its x must be 0 there (subtract the centre's x "
              "from every x of the file: there is no key for an offset)";
  if (ps->table_line && at != NULL && sscanf(at, "point %lu", &k) == 1 &&
      k >= 1 && k <= ps->plines.n)
    snprintf(ps->err, ps->errlen, "[profile] table = %s, line %.0f: %s",
             ps->table, ps->plines.v[k - 1], msg);
  else
    snprintf(ps->err, ps->errlen, "[profile]%s%s: %s",
             ps->table_line ? " table = " : "",
             ps->table_line ? ps->table : "", msg);
  n = strlen(ps->err);
  const table_spike *sp = &ps->cf->table.spike;
  if (ps->table_line && sp->line > 0) {
    /* a spike of the file named as the likelier cause (and no word of
     * monotone, which does not remove it) */
    char spike[2 * CLI_ERR_LEN], rest[2 * CLI_ERR_LEN];
    table_spike_words(sp, ps->table, ps->cf->units == FW_UNITS_SI,
                      ps->x_scale, ps->f_scale, spike, sizeof spike);
    snprintf(rest, sizeof rest, "%s", ps->err);
    snprintf(ps->err, ps->errlen, "%s; the likelier cause, a single bad "
             "point of the file: %s", rest, spike);
  } else if (n + 1 < ps->errlen)
    snprintf(ps->err + n, ps->errlen - n, "%s", way_out);
}

/* A trace across the whole pad without symmetrize = yes: refused with the
 * key that folds it. */
static int full_trace(parser *ps) {
  size_t lo, n = ps->px.n, i;
  int si = ps->cf->units == FW_UNITS_SI;
  char where[1100] = "[profile]", f[3][64], x[3][64];
  if (ps->symmetrize || !profile_looks_full(&ps->px, &ps->pf, &lo))
    return 0;
  if (ps->table_line && lo < ps->plines.n)
    snprintf(where, sizeof where, "[profile] table = %s, lines %.0f to "
             "%.0f", ps->table, ps->plines.v[0], ps->plines.v[n - 1]);
  for (i = 0; i < 3; i++) { /* the first point, the lowest, the last */
    size_t k = i == 0 ? 0 : i == 1 ? lo : n - 1;
    table_length(si, ps->pf.v[k], ps->f_scale, 4, f[i], sizeof f[i]);
    table_length(si, ps->px.v[k], ps->x_scale, 4, x[i], sizeof x[i]);
  }
  snprintf(ps->err, ps->errlen, "%s: f falls from %s at x = %s to %s at "
           "x = %s and rises again to %s at x = %s: a trace across the "
           "whole pad; symmetrize = yes in [profile] folds it about its "
           "middle%s", where, f[0], x[0], f[1], x[1], f[2], x[2],
           ps->monotone ? " (monotone = yes alone would flatten its falling "
                          "half)" : "");
  return -1;
}

static void set_table_span(parser *ps);

/* smooth = cutoff: the filter, or why not. */
static int smooth_profile(parser *ps) {
  int rc = profile_smooth(&ps->px, &ps->pf, ps->smooth * ps->x_scale);
  if (rc == -2)
    snprintf(ps->err, ps->errlen, "out of memory");
  else if (rc != 0) {
    /* a unit slip of the table, the likelier cause, first */
    char fix[256] = "";
    set_table_span(ps);
    ps->cf->profile_table = 1; /* for the fix only: the case is refused */
    if (table_unit_fix(ps->cf, 1, fix, sizeof fix - 32))
      strcat(fix, ", which would explain this: ");
    snprintf(ps->err, ps->errlen, "%sline %d: [profile] smooth = %g: too "
             "short for the spacing of the points (%.3g %s on average; each "
             "point needs 2 others within the cutoff): give a cutoff of 10 "
             "to 30 times the spacing", fix, ps->smooth_line, ps->smooth,
             ps->cf->table.spacing, length_unit(ps, ps->x_scale));
  }
  return rc == 0 ? 0 : -1;
}

/* symmetrize = yes folds a trace about its middle: one that stops inside
 * the pad (an end hardly above the middle, below HALF_TRACE_RISE of the
 * other end's rise) would fold into a different pad, and is refused. */
#define HALF_TRACE_RISE 0.1
static int half_trace(parser *ps) {
  size_t n = ps->px.n, k, low;
  const char *xu = length_unit(ps, ps->x_scale);
  const char *fu = length_unit(ps, ps->f_scale);
  double xs = ps->x_scale, fs = ps->f_scale, mid;
  if (!ps->symmetrize || n < 5)
    return 0;
  for (k = 1; k < n; k++)
    if (!(ps->px.v[k] > ps->px.v[k - 1]))
      return 0; /* refused by profile_symmetrize, with the point */
  if (!(profile_end_rise(&ps->px, &ps->pf, &mid) < HALF_TRACE_RISE))
    return 0;
  low = ps->pf.v[0] < ps->pf.v[n - 1] ? 0 : n - 1;
  snprintf(ps->err, ps->errlen, "[profile]%s%s: symmetrize = yes folds a "
           "trace across the whole pad about its middle, but this one rises "
           "at one end only: f = %.6g %s at x = %.6g %s (an end), %.6g %s at "
           "x = %.6g %s (the middle), %.6g %s at x = %.6g %s (the other "
           "end). It looks truncated (it stops inside the pad): export the "
           "trace from edge to edge, or, for a trace that starts at the "
           "pad's centre, leave out symmetrize",
           ps->table_line ? " table = " : "", ps->table_line ? ps->table : "",
           ps->pf.v[low] / fs, fu, ps->px.v[low] / xs, xu, mid / fs, fu,
           0.5 * (ps->px.v[0] + ps->px.v[n - 1]) / xs, xu,
           ps->pf.v[n - 1 - low] / fs, fu, ps->px.v[n - 1 - low] / xs, xu);
  return -1;
}

/* A trace whose x falls from point to point (traced right to left): its
 * points in reverse order (said in a note, case_file_notes); one whose x
 * falls at its start but not throughout is refused at the first point
 * that is not below the one before. */
static int reverse_trace(parser *ps) {
  long bad = profile_reverse_falling(&ps->px, &ps->pf, &ps->plines);
  char xa[64], xb[64], where[1100] = "[profile]";
  if (bad <= 1) {
    ps->cf->table.reversed = bad == 1;
    return 0;
  }
  x_length(ps, ps->px.v[bad - 1], xa, sizeof xa);
  x_length(ps, ps->px.v[bad - 2], xb, sizeof xb);
  if (ps->table_line && (size_t)bad <= ps->plines.n)
    snprintf(where, sizeof where, "[profile] table = %s, line %.0f",
             ps->table, ps->plines.v[bad - 1]);
  snprintf(ps->err, ps->errlen, "%s: point %ld has x = %s, not below x = %s "
           "of point %ld (x falls from point 1 to point 2: x must fall from "
           "point to point, a trace from right to left, or rise from point "
           "to point)", where, bad, xa, xb, bad - 1);
  return -1;
}

/* symmetrize, smooth and monotone: the points made into a profile table. */
static int fix_profile(parser *ps) {
  if (full_trace(ps) != 0 || half_trace(ps) != 0)
    return -1;
  if (ps->symmetrize) {
    long bad = profile_symmetrize(&ps->px, &ps->pf, &ps->plines);
    if (bad == -2) {
      snprintf(ps->err, ps->errlen, "out of memory");
      return -1;
    }
    if (bad > 0) {
      char xa[64], xb[64];
      x_length(ps, ps->px.v[bad - 1], xa, sizeof xa);
      x_length(ps, ps->px.v[bad - 2], xb, sizeof xb);
      if (ps->table_line && (size_t)bad <= ps->plines.n)
        snprintf(ps->err, ps->errlen, "[profile] table = %s, line %.0f: "
                 "point %ld has x = %s, not above x = %s of point %ld "
                 "(symmetrize = yes needs x increasing, or decreasing, across "
                 "the trace)",
                 ps->table, ps->plines.v[bad - 1], bad, xa, xb, bad - 1);
      else
        snprintf(ps->err, ps->errlen, "[profile]: point %ld has x = %s, "
                 "not above x = %s of point %ld (symmetrize = yes needs x "
                 "increasing, or decreasing, across the trace)", bad, xa, xb,
                 bad - 1);
      return -1;
    }
  }
  /* with smooth, the isotonic fit first, its steps then rounded by the
   * filter, and the fit again where the filter left a dip */
  double step = 0.0;
  if (ps->monotone && ps->smooth > 0)
    step = profile_monotone(&ps->pf);
  if (!isnan(step) && ps->smooth > 0 && smooth_profile(ps) != 0)
    return -1;
  if (!isnan(step) && ps->monotone)
    step = fmax(step, profile_monotone(&ps->pf));
  if (isnan(step)) {
    snprintf(ps->err, ps->errlen, "out of memory");
    return -1;
  }
  ps->cf->table.monotone_step = step;
  return 0;
}

/* What the table spans, for messages. */
static void set_table_span(parser *ps) {
  case_table *t = &ps->cf->table;
  size_t n = ps->px.n, k = 0;
  while (k + 1 < n && ps->pf.v[k + 1] == ps->pf.v[0])
    k++;
  t->x_max = ps->px.v[n - 1];
  t->f_rise = ps->pf.v[n - 1] - ps->pf.v[0];
  t->x_flat = ps->px.v[k];
  t->x_scale = ps->x_scale;
  t->f_scale = ps->f_scale;
  t->monotone = ps->monotone;
  t->smooth = ps->smooth;
}

/* The table file's most suspicious point, for messages: the largest
 * second difference, f against the mean of its two neighbours, as read. */
static void find_outlier(parser *ps) {
  case_table *t = &ps->cf->table;
  const double *f = ps->pf.v;
  double worst = 0;
  size_t k;
  for (k = 1; k + 1 < ps->pf.n && k < ps->plines.n; k++) {
    double off = f[k] - 0.5 * (f[k - 1] + f[k + 1]);
    if (fabs(off) > worst) {
      worst = fabs(off);
      t->outlier_line = (int)ps->plines.v[k];
      t->outlier_x = ps->px.v[k];
      t->outlier_f = f[k];
      t->outlier_off = off;
    }
  }
}

/* The table of [profile] into the parameter set: its points from the CSV
 * file (relative to the case file's directory) or the inline lists. */
static int build_profile(parser *ps) {
  int given = ps->table_line || ps->x_line || ps->f_line;
  if (!ps->profile_table) {
    if (given) {
      ps->line = ps->table_line ? ps->table_line
                 : ps->x_line   ? ps->x_line
                                : ps->f_line;
      fail(ps, "[profile] needs profile = table in [case]");
    }
    return given ? -1 : 0;
  }
  if (ps->table_line && (ps->x_line || ps->f_line)) {
    ps->line = ps->x_line ? ps->x_line : ps->f_line;
    fail(ps, "[profile]: give table = FILE or the lists x, f, not both");
    return -1;
  }
  if (ps->table_line) {
    char *full = ps->cf->table.file;
    size_t cap = sizeof ps->cf->table.file;
    const char *slash = strrchr(ps->path, '/');
    if (ps->table[0] == '/' || slash == NULL)
      snprintf(full, cap, "%s", ps->table);
    else
      snprintf(full, cap, "%.*s/%s", (int)(slash - ps->path), ps->path,
               ps->table);
    if (profile_table_read(full, ps->col_x, ps->col_f, &ps->px, &ps->pf,
                           &ps->plines, &ps->cf->table.footer, ps->err,
                           ps->errlen) != 0) {
      const char *why = strstr(ps->err, ": cannot open: ");
      if (why != NULL) { /* the file missing: named by its key and line */
        char reason[128];
        snprintf(reason, sizeof reason, "%s", why + strlen(": cannot open: "));
        ps->line = ps->table_line;
        ps->err[0] = '\0';
        fail(ps, "[profile] table = %s: cannot open %s: %s", ps->table, full,
             reason);
      }
      return -1;
    }
    if (ps->px.n == 0) {
      ps->line = ps->table_line;
      fail(ps, "[profile] table = %s: the file has no points", ps->table);
      return -1;
    }
  } else if (!ps->x_line || !ps->f_line) {
    ps->line = case_file_key_line(ps->cf, "case", "profile");
    fail(ps, "profile = table needs [profile] table = FILE, or x and f");
    return -1;
  } else if (ps->px.n != ps->pf.n) {
    ps->line = ps->f_line;
    fail(ps, "[profile]: x has %zu entries, f has %zu", ps->px.n, ps->pf.n);
    return -1;
  }
  if ((ps->x_unit_line || ps->f_unit_line) && ps->cf->units != FW_UNITS_SI) {
    ps->line = ps->x_unit_line ? ps->x_unit_line : ps->f_unit_line;
    fail(ps, "[profile] x_unit and f_unit need units = si (dimensionless "
         "tables are in x/R, f/R)");
    return -1;
  }
  if (ps->table_line) {
    find_outlier(ps);
    table_spike_find(ps->px.v, ps->pf.v, ps->plines.v, ps->px.n,
                     &ps->cf->table.spike);
  }
  ps->cf->table.spacing = ps->px.n > 1 ? fabs(ps->px.v[ps->px.n - 1] -
                                              ps->px.v[0]) /
                                             (double)(ps->px.n - 1)
                                       : 0.0;
  scale(&ps->px, ps->x_scale);
  scale(&ps->pf, ps->f_scale);
  if (reverse_trace(ps) != 0 || fix_profile(ps) != 0)
    return -1;
  if (fw_params_set_profile_table(ps->cf->prm, ps->px.n, ps->px.v,
                                  ps->pf.v) != FW_OK) {
    profile_refused(ps);
    return -1;
  }
  ps->cf->profile_table = 1;
  set_table_span(ps);
  return 0;
}

static int missing_fix(const case_file *cf, char *msg, size_t cap,
                       const char *also);

/* The refusal of a case without report: with every [case] key it lacks
 * (the library names them; cf's parameter set is refused anyway), "E is
 * missing (...): add to [case] ...; also [solver] report is missing: ...",
 * so that one message names every missing key. */
static void report_missing(case_file *cf, char *err, size_t errlen) {
  static const char REPORT[] = "[solver] report is missing: add for "
                               "example report = 1e3, 1e4, 1e5, 1e6";
  char also[sizeof REPORT + 8];
  fw_case *c = NULL;
  int st = fw_case_create(cf->prm, &c);
  fw_case_destroy(c);
  snprintf(err, errlen, "%s", st == FW_OK ? "" : fw_params_errmsg(cf->prm));
  snprintf(also, sizeof also, "; also %s", REPORT);
  if (!missing_fix(cf, err, errlen, also))
    snprintf(err, errlen, "%s", REPORT);
}

/* Checks and defaults once the whole file is read. */
static int finish(parser *ps) {
  case_file *cf = ps->cf;
  double v;
  int st;
  if (ps->entries == 0) {
    snprintf(ps->err, ps->errlen, "no [case] or [solver] keys: this is not "
             "a fretwear case file (fretwear init si > case.ini writes one)");
    return -1;
  }
  if (build_params(ps) != 0 || build_profile(ps) != 0)
    return -1;
  if (cf->n_report == 0 && !cf->report_steady && !cf->report_inf) {
    report_missing(cf, ps->err, ps->errlen);
    return -1;
  }
  if (case_file_key_line(cf, "solver", "mesh_tol") != 0 && !cf->nodes_auto) {
    snprintf(ps->err, ps->errlen, "line %d: mesh_tol is the tolerance of "
             "nodes = auto: add nodes = auto, or leave mesh_tol out",
             case_file_key_line(cf, "solver", "mesh_tol"));
    return -1;
  }
  if (cf->nodes_auto && cf->n_report == 0) {
    snprintf(ps->err, ps->errlen, "line %d: nodes = auto chooses the mesh "
             "at the last report N: report needs a number of cycles (steady "
             "and inf alone give none)",
             case_file_key_line(cf, "solver", "nodes"));
    return -1;
  }
  cf->mesh_error |= cf->nodes_auto; /* its estimates are reported */
  if (fw_params_get(cf->prm, FW_NODES, &v) == FW_ERR_MISSING_PARAM) {
    st = fw_params_set(cf->prm, FW_NODES, DEFAULT_NODES);
    if (st != FW_OK) {
      snprintf(ps->err, ps->errlen, "nodes = %d: %s", DEFAULT_NODES,
               fw_params_errmsg(cf->prm));
      return -1;
    }
  }
  st = fw_params_set(cf->prm, FW_SCHEME, cf->scheme);
  if (st != FW_OK) {
    snprintf(ps->err, ps->errlen, "scheme: %s", fw_params_errmsg(cf->prm));
    return -1;
  }
  cf->has_mu = fw_params_get(cf->prm, FW_MU, &v) == FW_OK;
  return 0;
}

/* File name without directories and without the last extension. */
static void set_name(case_file *cf, const char *path) {
  const char *base = strrchr(path, '/');
  const char *dot;
  size_t len;
  base = base != NULL ? base + 1 : path;
  dot = strrchr(base, '.');
  len = dot != NULL && dot != base ? (size_t)(dot - base) : strlen(base);
  if (len >= sizeof cf->name)
    len = sizeof cf->name - 1;
  memcpy(cf->name, base, len);
  cf->name[len] = '\0';
}

/* Run inih over the open file; 0 if it and every entry were fine. */
static int parse_file(parser *ps) {
  int ret = ini_parse_stream(read_line, ps, on_entry, ps);
  if (ferror(ps->fp)) {
    snprintf(ps->err, ps->errlen, "read error: %s", strerror(errno));
    return -1;
  }
  /* a file of something else (a profilometer export with its own header
   * lines, a table of points) fails before any section of a case file */
  static const char not_a_case[] =
      "this is not a fretwear case file (a table of points? it is named by "
      "[profile] table = FILE in a case file; fretwear init si > case.ini "
      "writes one)";
  static const char no_section[] =
      ", and no [case], [solver], [profile] or [fatigue] section before it: "
      "a case file's keys go under [case] and [solver] (fretwear init si > "
      "case.ini writes one); a table of points (a profilometer export) is "
      "named by [profile] table = FILE in a case file";
  if (ps->fail_line != 0 && (ret <= 0 || ret >= ps->fail_line)) {
    size_t n = strlen(ps->err);
    if ((ps->known_line == 0 || ps->known_line > ps->fail_line) &&
        n < ps->errlen)
      snprintf(ps->err + n, ps->errlen - n, "%s", no_section);
    return -1; /* the message is in ps->err */
  }
  if (ret > 0 && ps->entries == 0 && ps->sections == 0) {
    snprintf(ps->err, ps->errlen, "line %d: no [section] or key = value "
             "before it: %s", ret, not_a_case);
    return -1;
  }
  if (ret > 0) {
    snprintf(ps->err, ps->errlen,
             "line %d: expected [section] or key = value%s", ret,
             ps->known_line == 0 || ps->known_line > ret ? no_section : "");
    return -1;
  }
  if (ret < 0) {
    snprintf(ps->err, ps->errlen, "out of memory");
    return -1;
  }
  return 0;
}

int case_file_read_stream(FILE *fp, const char *path, case_file *cf,
                          char *err, size_t errlen) {
  parser ps;
  int rc;
  skip_byte_order_mark(fp);
  memset(cf, 0, sizeof *cf);
  memset(&ps, 0, sizeof ps);
  cf->path = path;
  cf->units = FW_UNITS_DIMENSIONLESS;
  cf->dN_ratio = 0.02;
  cf->dN_max = HUGE_VAL;
  cf->mesh_tol = 1e-3;
  cf->scheme = FW_SCHEME_BDF2;
  cf->adaptive = 1;
  set_name(cf, path);
  ps.col_x = 1;
  ps.col_f = 2;
  ps.x_scale = ps.f_scale = 1.0;
  ps.cf = cf;
  ps.err = err;
  ps.errlen = errlen;
  ps.fp = fp;
  ps.path = path;
  rc = parse_file(&ps);
  if (rc == 0)
    rc = finish(&ps);
  number_list_free(&ps.px);
  number_list_free(&ps.pf);
  number_list_free(&ps.plines);
  if (rc != 0)
    case_file_free(cf);
  return rc;
}

int case_file_read(const char *path, case_file *cf, char *err, size_t errlen) {
  FILE *fp = fopen(path, "r");
  int rc;
  if (fp == NULL) {
    memset(cf, 0, sizeof *cf);
    snprintf(err, errlen, "cannot open: %s", strerror(errno));
    return -1;
  }
  if (utf16_byte_order_mark(fp)) {
    memset(cf, 0, sizeof *cf);
    fclose(fp);
    snprintf(err, errlen, UTF16_TEXT);
    return -1;
  }
  if (file_looks_binary(fp)) {
    memset(cf, 0, sizeof *cf);
    fclose(fp);
    snprintf(err, errlen, "not a text file: a case file is an INI text "
             "(fretwear init si > case.ini writes one)");
    return -1;
  }
  rc = case_file_read_stream(fp, path, cf, err, errlen);
  fclose(fp);
  return rc;
}

void case_file_free(case_file *cf) {
  fw_params_destroy(cf->prm);
  free(cf->report);
  memset(cf, 0, sizeof *cf);
}

void case_file_notes(const case_file *cf, FILE *fp) {
  if (cf->profile_table && cf->table.reversed)
    fprintf(fp, "fretwear: %s: note: [profile] %s%s: x falls from point to "
            "point (a trace from right to left): its points are read in "
            "reverse order\n", cf->path, cf->table.file[0] != '\0' ? "table = "
            : "x", cf->table.file);
  if (cf->profile_table && cf->table.footer.first > 0) {
    const table_footer *t = &cf->table.footer;
    char lines[64];
    if (t->last > t->first)
      snprintf(lines, sizeof lines, "lines %d to %d", t->first, t->last);
    else
      snprintf(lines, sizeof lines, "line %d", t->first);
    fprintf(fp, "fretwear: %s: note: [profile] table = %s: %s, after the "
            "last point, %s no point%s (the first: '%s'): skipped, as the "
            "header lines before the first point are\n", cf->path,
            cf->table.file, lines, t->last > t->first ? "are" : "is",
            t->last > t->first ? "s" : "", t->text);
  }
}

int case_file_key_line(const case_file *cf, const char *section,
                       const char *name) {
  for (size_t i = 0; i < cf->n_key_lines; i++)
    if ((section == NULL || strcmp(cf->key_lines[i].section, section) == 0) &&
        strcmp(cf->key_lines[i].name, name) == 0)
      return cf->key_lines[i].line;
  return 0;
}

/* The value of key name as read from [case] or [solver], or NULL. */
static const case_input *input_of(const case_file *cf, const char *name) {
  for (size_t i = 0; i < cf->n_inputs; i++)
    if (strcmp(cf->inputs[i].name, name) == 0)
      return &cf->inputs[i];
  return NULL;
}

/* Every "name = <number>" in msg whose number is a value of the file,
 * written as the shortest form that reads back (0.59999999999999998 as
 * 0.6), into out. */
static void short_values(const case_file *cf, const char *msg, char *out,
                         size_t cap) {
  const char *p = msg;
  size_t n = 0;
  out[0] = '\0';
  while (*p != '\0' && n + 1 < cap) {
    const char *eq = strstr(p, " = ");
    const char *name = eq;
    if (eq == NULL)
      break;
    while (name > msg && (isalnum((unsigned char)name[-1]) || name[-1] == '_'))
      name--;
    char key[32], *end, buf[32];
    size_t len = (size_t)(eq - name);
    double v = strtod(eq + 3, &end);
    const case_input *in = NULL;
    if (len > 0 && len < sizeof key && end != eq + 3) {
      memcpy(key, name, len);
      key[len] = '\0';
      in = input_of(cf, key);
    }
    if (in != NULL && v == in->value) {
      snprintf(buf, sizeof buf, "%.15g", v);
      if (strtod(buf, NULL) != v)
        number_format(buf, sizeof buf, v);
      n += (size_t)snprintf(out + n, cap - n, "%.*s%s", (int)(eq + 3 - p), p,
                            buf);
      p = end;
    } else {
      n += (size_t)snprintf(out + n, cap - n, "%.*s", (int)(eq + 3 - p), p);
      p = eq + 3;
    }
  }
  if (n + 1 < cap)
    snprintf(out + n, cap - n, "%s", p);
}

/* Most required keys a case can lack. */
#define MISSING_MAX 16

/* The library names the first missing key with why it is needed and the
 * others after it by name, "gamma is missing (...); also missing: nu,
 * Kw": the length of its message err up to those others. */
#define ALSO_MISSING "; also missing: "
static int first_missing(const char *err) {
  const char *also = strstr(err, ALSO_MISSING);
  return (int)(also != NULL ? (size_t)(also - err) : strlen(err));
}

/* The other missing keys, each with why it is needed: with name given its
 * example value (in the case's parameter set, which is refused anyway),
 * the next one the library names first is appended, "; also nu is missing
 * (...): add to [case] nu = 0.3", until none is. */
static void missing_others(const case_file *cf, const char *name,
                           const char *value, char *msg, size_t cap) {
  char next[32];
  int i, system = cf->units == FW_UNITS_SI ? KEY_SI : KEY_DIMLESS;
  for (i = 0; i < MISSING_MAX; i++) {
    const param_spec *spec = find_param("case", name);
    const char *err;
    fw_case *c = NULL;
    size_t len, k = strlen(msg);
    int st;
    if (spec == NULL ||
        fw_params_set(cf->prm, spec->key, strtod(value, NULL)) != FW_OK)
      return;
    st = fw_case_create(cf->prm, &c);
    fw_case_destroy(c);
    err = fw_params_errmsg(cf->prm);
    len = strspn(err, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                      "_");
    if (st == FW_OK || len == 0 || len >= sizeof next ||
        strncmp(err + len, " is missing", 11) != 0)
      return;
    memcpy(next, err, len);
    next[len] = '\0';
    value = key_example(next, system);
    if (value == NULL || k + 1 >= cap)
      return;
    snprintf(msg + k, cap - k, "; also %.*s: add to [case] %s = %s",
             first_missing(err), err, next, value);
    name = next;
  }
}

/* "NAME is missing (...)" of a required [case] key: the line to add
 * appended, "...: add to [case]: mu = 0.5", then the other missing keys
 * and also (another missing key's message, "; also ...", or ""); 1 if it
 * was. */
static int missing_fix(const case_file *cf, char *msg, size_t cap,
                       const char *also) {
  size_t len = strspn(msg, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                           "_"), k;
  char name[32];
  const char *value;
  if (len == 0 || len >= sizeof name || strncmp(msg + len, " is missing", 11))
    return 0;
  memcpy(name, msg, len);
  name[len] = '\0';
  value = key_example(name, cf->units == FW_UNITS_SI ? KEY_SI : KEY_DIMLESS);
  if (value == NULL)
    return 0;
  msg[first_missing(msg)] = '\0'; /* the others again, with their whys */
  k = strlen(msg);
  if (k + 1 >= cap)
    return 0;
  snprintf(msg + k, cap - k, ": add to [case] a line such as %s = %s",
           name, value);
  missing_others(cf, name, value, msg, cap);
  k = strlen(msg);
  if (k + 1 < cap)
    snprintf(msg + k, cap - k, "%s (fretwear run --help lists every key)",
             also);
  return 1;
}

/* Q_star >= mu P by more than these factors: P is likely not in N per
 * metre (a force in N, or N/mm: also the fix for N/mm). */
#define GROSS_SLIP_UNIT_RATIO 10.0
#define GROSS_SLIP_MM_RATIO 100.0

/* The library's refusal of Q_star >= mu P (in msg) by a large factor: the
 * unit of P said, and from the 1000 of N/mm against N/m on the fix of P
 * appended (once). */
static void gross_slip_hint(const case_file *cf, char *msg, size_t cap) {
  const char *at = strstr(msg, "Q_star = ");
  double Qs, muP, P = NAN;
  size_t i, len = strlen(msg);
  if (at == NULL || strstr(msg, "times mu P") != NULL ||
      sscanf(at, "Q_star = %lg must be < mu P = %lg", &Qs, &muP) != 2 ||
      !(Qs > GROSS_SLIP_UNIT_RATIO * muP))
    return;
  for (i = 0; i < cf->n_inputs; i++)
    if (strcmp(cf->inputs[i].name, "P") == 0)
      P = cf->inputs[i].value;
  if (!isfinite(P) || len + 1 >= cap)
    return;
  int k = snprintf(msg + len, cap - len, "; Q_star is %.3g times mu P: P is "
                   "in N per metre of contact length, as Q_star (a force in "
                   "N divided by the contact's length)", Qs / muP);
  if (Qs > GROSS_SLIP_MM_RATIO * muP && k > 0 && len + (size_t)k + 1 < cap)
    snprintf(msg + len + (size_t)k, cap - len - (size_t)k,
             ": if P is in N/mm, write P = %.6g", P * 1e3);
}

void case_file_locate(const case_file *cf, char *msg, size_t cap) {
  const char *section = NULL, *p = msg;
  char name[32], out[2 * CLI_ERR_LEN];
  size_t len;
  int line;
  gross_slip_hint(cf, msg, cap);
  if (strncmp(msg, "line ", 5) == 0 || missing_fix(cf, msg, cap, ""))
    return;
  if (strncmp(msg, "report entry ", 13) == 0 &&
      (line = case_file_key_line(cf, "solver", "report")) != 0) {
    snprintf(out, sizeof out, "line %d: %s", line, msg);
    snprintf(msg, cap, "%s", out);
    return;
  }
  if (strncmp(msg, "Q*/(mu P) = ", 12) == 0 &&
      ((line = case_file_key_line(cf, "case", "Q_star")) != 0 ||
       (line = case_file_key_line(cf, "case", "Q_bar")) != 0)) {
    /* the ratio of loads: the line of the tangential one */
    snprintf(out, sizeof out, "line %d: %s", line, msg);
    snprintf(msg, cap, "%s", out);
    return;
  }
  if (strncmp(p, "[fatigue] ", 10) == 0) {
    section = "fatigue";
    p += 10;
  } else if (strncmp(p, "[profile] ", 10) == 0) {
    section = "profile";
    p += 10;
  }
  len = strspn(p, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                  "0123456789_");
  if (len == 0 || len >= sizeof name || strncmp(p + len, " = ", 3) != 0)
    return;
  memcpy(name, p, len);
  name[len] = '\0';
  line = case_file_key_line(cf, section, name);
  if (line == 0)
    return;
  short_values(cf, msg, out, sizeof out);
  snprintf(msg, cap, "line %d: %s", line, out);
}

size_t case_file_n_records(const case_file *cf) {
  return 1 + cf->n_report + (size_t)cf->report_steady + (size_t)cf->report_inf;
}

const char *case_file_units_name(fw_units units) {
  return units == FW_UNITS_SI ? "si" : "dimensionless";
}
