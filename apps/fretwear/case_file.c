/*
 * Case-file reader: libinih calls on_entry for every "key = value"; the
 * values are checked as they come and kept until the end of the file, when
 * the unit system is known and they go into an fw_params.
 */
#include "case_file.h"
#include "profile_input.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

/* Number of nodes when [solver] nodes is not given (the library's default). */
#define DEFAULT_NODES 200

/* Largest report cycle count: whole numbers stay exact up to 2^53. */
#define MAX_REPORT 9007199254740992.0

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
  int line; /* line just read */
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

/* ------------------------------------------------------------ options */

static int set_profile(parser *ps, const char *value) {
  if (strcmp(value, "table") == 0)
    ps->profile_table = 1;
  else if (strcmp(value, "flat_rounded") != 0)
    return fail(ps, "profile = '%s': expected flat_rounded or table", value);
  return 1;
}

/* [profile] table = FILE, or x = ..., f = ... (comma-separated, continued
 * on indented lines, which inih hands over as the same key again). */
static int handle_profile(parser *ps, const char *name, const char *value) {
  char why[CLI_ERR_LEN];
  int *line = strcmp(name, "table") == 0 ? &ps->table_line
              : strcmp(name, "x") == 0   ? &ps->x_line
              : strcmp(name, "f") == 0   ? &ps->f_line
                                         : NULL;
  if (line == NULL)
    return fail(ps, "unknown key '%s' in [profile]", name);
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
  if (strcmp(value, "dimensionless") == 0)
    ps->cf->units = FW_UNITS_DIMENSIONLESS;
  else if (strcmp(value, "si") == 0)
    ps->cf->units = FW_UNITS_SI;
  else
    return fail(ps, "units = '%s': expected dimensionless or si", value);
  return 1;
}

/* A positive finite number (dN_ratio, dN_max). */
static int set_positive(parser *ps, const char *name, const char *value,
                        double *out) {
  const char *why = parse_number(value, out);
  if (why != NULL)
    return fail(ps, "%s = '%s': %s", name, value, why);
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

/* The time scheme of the blocks: bdf2 (the default here: L-stable, so the
 * growing blocks never ring) or trapezoid (the paper's rule (6.3)). */
static int set_scheme(parser *ps, const char *value) {
  if (strcmp(value, "bdf2") == 0)
    ps->cf->scheme = FW_SCHEME_BDF2;
  else if (strcmp(value, "trapezoid") == 0)
    ps->cf->scheme = FW_SCHEME_TRAPEZOID;
  else
    return fail(ps, "scheme = '%s': expected bdf2 or trapezoid", value);
  return 1;
}

/* How the blocks are chosen: adaptive (the default: fw_advance, local error
 * control against rtol, atol) or growing (dN = max(1, dN_ratio N)). */
static int set_stepping(parser *ps, const char *value) {
  if (strcmp(value, "adaptive") == 0)
    ps->cf->adaptive = 1;
  else if (strcmp(value, "growing") == 0)
    ps->cf->adaptive = 0;
  else
    return fail(ps, "stepping = '%s': expected adaptive or growing", value);
  return 1;
}

/* Whether every report also carries the mesh-error estimate (a companion
 * run on twice the nodes). */
static int set_mesh_error(parser *ps, const char *value) {
  if (strcmp(value, "yes") == 0)
    ps->cf->mesh_error = 1;
  else if (strcmp(value, "no") == 0)
    ps->cf->mesh_error = 0;
  else
    return fail(ps, "mesh_error = '%s': expected yes or no", value);
  return 1;
}

/* One entry of the report list, already cut out and trimmed. */
static int add_report(parser *ps, const char *tok) {
  case_file *cf = ps->cf;
  double v;
  const char *why = parse_number(tok, &v);
  if (why != NULL)
    return fail(ps, "report entry '%s': %s", tok, why);
  if (v <= 0.0 || v != floor(v) || v > MAX_REPORT)
    return fail(ps, "report entry %s: must be a whole number of cycles > 0",
                tok);
  if (cf->n_report > 0 && v <= cf->report[cf->n_report - 1])
    return fail(ps, "report entry %s: the list must be ascending", tok);
  cf->report[cf->n_report++] = v;
  return 1;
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

/* "1e3, 1e4, ...": comma-separated, blanks allowed around entries. */
static int set_report(parser *ps, const char *value) {
  case_file *cf = ps->cf;
  size_t cap = 1;
  const char *p;
  for (p = value; *p != '\0'; p++)
    cap += (*p == ',');
  cf->report = malloc(cap * sizeof *cf->report);
  if (cf->report == NULL)
    return fail(ps, "out of memory");
  for (p = value;; p++) {
    char tok[64];
    size_t len = strcspn(p, ",");
    if (!cut_entry(p, len, tok, sizeof tok))
      return fail(ps, "report = '%s': empty or overlong entry", value);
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
};
#define N_OPTIONS (sizeof OPTIONS / sizeof OPTIONS[0])

/* ------------------------------------------------------------ entries */

static int handle_option(parser *ps, size_t i, const char *value) {
  if (ps->options_seen & (1u << i))
    return fail(ps, "%s given twice", OPTIONS[i].name);
  ps->options_seen |= 1u << i;
  return OPTIONS[i].set(ps, value);
}

static int handle_param(parser *ps, const param_spec *spec,
                        const char *value) {
  const char *name = fw_param_name(spec->key);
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
    return fail(ps, "%s = '%s': %s", name, value, why);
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

static int on_entry(void *user, const char *section, const char *name,
                    const char *value) {
  parser *ps = user;
  const param_spec *spec;
  size_t i;
  if (ps->fail_line != 0)
    return 1; /* only the first problem is reported */
  if (strcmp(section, "profile") == 0)
    return handle_profile(ps, name, value);
  if (strcmp(section, "fatigue") == 0)
    return 1; /* read by fretwear stress and fatigue (stress_cmd.c) */
  if (strcmp(section, "case") != 0 && strcmp(section, "solver") != 0)
    return section[0] == '\0'
               ? fail(ps, "key '%s' outside a section", name)
               : fail(ps, "unknown section [%s]", section);
  for (i = 0; i < N_OPTIONS; i++)
    if (strcmp(section, OPTIONS[i].section) == 0 &&
        strcmp(name, OPTIONS[i].name) == 0)
      return handle_option(ps, i, value);
  spec = find_param(section, name);
  if (spec != NULL)
    return handle_param(ps, spec, value);
  return fail(ps, "unknown key '%s' in [%s]", name, section);
}

/* fgets that counts lines and refuses lines longer than inih's buffer. */
static char *read_line(char *str, int num, void *stream) {
  parser *ps = stream;
  size_t len;
  if (fgets(str, num, ps->fp) == NULL)
    return NULL;
  ps->line++;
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
    if (st != FW_OK) {
      const char *msg = fw_params_errmsg(cf->prm);
      if (msg[0] != '\0') /* the library's message names key and value */
        fail(ps, "%s", msg);
      else
        fail(ps, "%s = %s: %s", fw_param_name(pv->spec->key), pv->text,
             fw_strerror(st));
      return -1;
    }
  }
  return 0;
}

/* The table of [profile] into the parameter set: its points from the CSV
 * file (relative to the case file's directory) or the inline lists. */
static int build_profile(parser *ps) {
  int given = ps->table_line || ps->x_line || ps->f_line;
  if (!ps->profile_table) {
    if (given)
      snprintf(ps->err, ps->errlen,
               "[profile] needs profile = table in [case]");
    return given ? -1 : 0;
  }
  if (ps->table_line && (ps->x_line || ps->f_line)) {
    snprintf(ps->err, ps->errlen,
             "[profile]: give table = FILE or the lists x, f, not both");
    return -1;
  }
  if (ps->table_line) {
    char full[2048];
    const char *slash = strrchr(ps->path, '/');
    if (ps->table[0] == '/' || slash == NULL)
      snprintf(full, sizeof full, "%s", ps->table);
    else
      snprintf(full, sizeof full, "%.*s/%s", (int)(slash - ps->path),
               ps->path, ps->table);
    if (profile_csv_read(full, &ps->px, &ps->pf, ps->err, ps->errlen) != 0)
      return -1;
  } else if (!ps->x_line || !ps->f_line) {
    snprintf(ps->err, ps->errlen,
             "profile = table needs [profile] table = FILE, or x and f");
    return -1;
  } else if (ps->px.n != ps->pf.n) {
    snprintf(ps->err, ps->errlen, "[profile]: x has %zu entries, f has %zu",
             ps->px.n, ps->pf.n);
    return -1;
  }
  if (fw_params_set_profile_table(ps->cf->prm, ps->px.n, ps->px.v,
                                  ps->pf.v) != FW_OK) {
    snprintf(ps->err, ps->errlen, "[profile]%s%s: %s",
             ps->table_line ? " " : "", ps->table_line ? ps->table : "",
             fw_params_errmsg(ps->cf->prm));
    return -1;
  }
  return 0;
}

/* Checks and defaults once the whole file is read. */
static int finish(parser *ps) {
  case_file *cf = ps->cf;
  double v;
  int st;
  if (cf->n_report == 0) {
    snprintf(ps->err, ps->errlen, "[solver] report is missing");
    return -1;
  }
  if (build_params(ps) != 0 || build_profile(ps) != 0)
    return -1;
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
  if (ps->fail_line != 0 && (ret <= 0 || ret >= ps->fail_line))
    return -1; /* the message is in ps->err */
  if (ret > 0) {
    snprintf(ps->err, ps->errlen,
             "line %d: expected [section] or key = value", ret);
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
  memset(cf, 0, sizeof *cf);
  memset(&ps, 0, sizeof ps);
  cf->units = FW_UNITS_DIMENSIONLESS;
  cf->dN_ratio = 0.02;
  cf->dN_max = HUGE_VAL;
  cf->scheme = FW_SCHEME_BDF2;
  cf->adaptive = 1;
  set_name(cf, path);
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
  rc = case_file_read_stream(fp, path, cf, err, errlen);
  fclose(fp);
  return rc;
}

void case_file_free(case_file *cf) {
  fw_params_destroy(cf->prm);
  free(cf->report);
  memset(cf, 0, sizeof *cf);
}

const char *case_file_units_name(fw_units units) {
  return units == FW_UNITS_SI ? "si" : "dimensionless";
}
