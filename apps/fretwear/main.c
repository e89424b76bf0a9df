/*
 * fretwear: the command-line tool of the fretwear library.
 *
 *   fretwear run CASE.ini [--json FILE] [--history FILE] [--csv-dir DIR]
 *                         [--progress] [--strict]
 *   fretwear table CASE.ini... [--strict]
 *   fretwear init si|dimensionless
 *   fretwear plot FILE.csv... [--out PREFIX] [--units si|dimensionless] [--p-max P]
 *   fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv
 *                   [--instants M] [--progress]
 *   fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv
 *                   [--instants M] [--progress]
 *   fretwear --version | --help;  fretwear COMMAND --help
 *
 * Exit status: 0 success, 1 a case was refused or failed, 2 usage error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "case_file.h"
#include "fatigue_section.h"
#include "fretwear.h"
#include "init.h"
#include "interrupt.h"
#include "keys.h"
#include "option_nearest.h"
#include "output.h"
#include "plausibility.h"
#include "number_format.h"
#include "plot.h"
#include "run.h"
#include "run_outputs.h"
#include "sort_doubles.h"
#include "stress_cmd.h"
#include "summary.h"
#include "table_hint.h"
#include "table_names.h"

enum { EXIT_REFUSED = 1, EXIT_USAGE = 2 };

static const char USAGE[] =
    "usage: fretwear run CASE.ini [--json FILE] [--history FILE] "
    "[--csv-dir DIR] [--progress]\n"
    "             [--strict]\n"
    "       fretwear table CASE.ini... [--strict]\n"
    "       fretwear init si|dimensionless\n"
    "       fretwear plot FILE.csv... [--out PREFIX] [--units si|dimensionless]\n"
    "             [--p-max P] [--x-range XMIN:XMAX]\n"
    "       fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv\n"
    "             [--instants M] [--progress] [--strict]\n"
    "       fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv\n"
    "             [--instants M] [--progress] [--strict]\n"
    "       fretwear --version | --help;  fretwear COMMAND --help\n";

static const char RUN_USAGE[] =
    "usage: fretwear run CASE.ini [--json FILE] [--history FILE] "
    "[--csv-dir DIR] [--progress]\n"
    "             [--strict]\n";

static const char TABLE_USAGE[] =
    "usage: fretwear table CASE.ini... [--strict]\n";

static const char INIT_USAGE[] =
    "usage: fretwear init si|dimensionless > case.ini\n";

static const char PLOT_USAGE[] =
    "usage: fretwear plot FILE.csv... [--out PREFIX] [--units si|dimensionless]\n"
    "             [--p-max P] [--x-range XMIN:XMAX]\n";

static const char HELP[] =
    "\n"
    "Fretting wear of a plane elastic contact under partial slip: a pad\n"
    "pressed by P and rubbed by a tangential load between -Q* and Q*, cycle\n"
    "after cycle. Wear law: dw/dN = 2 Kw |s| p per cycle (s the slip\n"
    "amplitude; a measured Archard coefficient k gives Kw = 2 k with k in\n"
    "m^3/(N m) = 1/Pa, Kw = 2e-9 k with k in mm^3/(N m)).\n"
    "\n"
    "init    prints a commented case file that runs as it is:\n"
    "        fretwear init si > case.ini\n"
    "run     runs one case file through its [solver] report list and prints\n"
    "        its table row (see table); fretwear run --help lists its\n"
    "        options and the units of the outputs.\n"
    "table   runs every case file and prints a Markdown table, one row per\n"
    "        case: a(0), c*, a(N) and (1-gamma)W(N) at each report N, a_inf,\n"
    "        (1-gamma)W_inf, the largest error estimates, the units.\n"
    "plot    PNG plots with gnuplot: a(N) and (1-gamma)W(N) from a history\n"
    "        CSV, p(x), q(x), s(x) and w(x) from profile CSVs.\n"
    "stress  runs the case to N (0: unworn, inf: the asymptote) and writes the\n"
    "        stresses at the points x,z of POINTS.csv over the load cycle, M\n"
    "        instants (default 21) per branch: x,z,branch,Q,sxx,szz,sxz,syy.\n"
    "fatigue the same to N, then SWT, Findley and Fatemi-Socie with their\n"
    "        critical planes at each point (constants from [fatigue]).\n"
    "\n"
    "OPENBLAS_NUM_THREADS is set to 1 unless it is set already (small solves\n"
    "are much faster single-threaded).\n";

static const char TABLE_HELP[] =
    "\n"
    "Runs every case file and prints one Markdown table on stdout, one row\n"
    "per case that ran (a refused case is named on stderr, the others are\n"
    "still tabulated, exit status 1). Columns:\n"
    "  case            the case file's name without .ini\n"
    "  a(0), c*        the unworn contact half-width and stick half-width\n"
    "  a(N), (1-gamma)W(N)  at each report N of any case (empty when a case\n"
    "                  does not report that N); W(N) is the worn area, one\n"
    "                  side, (1-gamma)W the part removed\n"
    "  N_steady, a(steady), (1-gamma)W(steady)  with report entry steady\n"
    "  a_inf, (1-gamma)W_inf  the asymptotic state (N -> infinity)\n"
    "  err a, err (1-gamma)W  the largest error estimates over the reports\n"
    "  units           the units of lengths and W; which errors the err\n"
    "                  columns hold: \"stepping only, n = 200, not the mesh's\n"
    "                  error (mesh_error = yes adds it)\" (the\n"
    "                  stepping's estimate, an upper one, often 10 to 200 x\n"
    "                  its true error, without the mesh's at n nodes, which\n"
    "                  is often larger) or \"stepping + mesh, n = 200\"\n"
    "                  (mesh_error = yes); nodes = auto's n\n"
    "Zeros are written 0 in every column (Kw = 0: nothing wears).\n"
    "Under the table, \"warnings:\", one line per warning of a case (as on\n"
    "stderr): - CASE: line L: what.\n"
    "Units (SI cases): lengths in m; W in m^2 (volume per metre of contact\n"
    "length, one side: m^3/m). Dimensionless: lengths in R, W in R^2.\n"
    "Options: --strict: every warning refuses its case (exit status 1; the\n"
    "others are still tabulated). fretwear run CASE.ini --json, --history,\n"
    "--csv-dir give the files of one case.\n";

static const char RUN_HELP[] =
    "\n"
    "Runs CASE.ini: from N = 0 through every entry of [solver] report.\n"
    "  --json FILE      the JSON summary: version, inputs with units, the\n"
    "                   derived dimensionless set, the history (\"-\": stdout)\n"
    "  --history FILE   one CSV row per report: " HISTORY_HEADER "\n"
    "                   (p_max, the largest nodal pressure, is mesh-dependent\n"
    "                   once the peak at the stick-slip boundary c* forms: it\n"
    "                   grows with nodes and does not converge)\n"
    "  --csv-dir DIR    profiles DIR/<case>_N<N>.csv at N = 0 and every report\n"
    "                   N (<case>_steady.csv, <case>_inf.csv), columns\n"
    "                   x,p,q,s,w,sigma_xx,p_err,w_err (DIR is made if missing,\n"
    "                   with its parents)\n"
    "  --progress       the progress line (N, a(N), time) on stderr also when\n"
    "                   it is not a terminal, one line per stretch\n"
    "  --strict         every warning (a value that looks like a unit slip)\n"
    "                   refuses the case, exit status 1, nothing run\n"
    "Every output path is checked before the run (two outputs that would be\n"
    "one file are refused); files appear when complete. Ctrl-C or SIGTERM\n"
    "is answered at once and stops the run at the end of its stretch of\n"
    "cycles (exit status 130 or 143); a second one stops it at once, keeping\n"
    "none of its files.\n"
    "The files on disk are of one run: an earlier run's JSON, history and\n"
    "profiles of the case in DIR are replaced only when this run completes\n"
    "(a note says so before the run). A run that fails or is interrupted\n"
    "keeps its history and profiles up to the last report N only if its\n"
    "output names held no earlier file; else the earlier files stay as\n"
    "they were. DIR/<case>_source.txt names the case file of the profiles:\n"
    "a case file of the same name from elsewhere is refused.\n"
    "Units (SI cases): x, a, c*, s, w in m; p, q, sigma_xx in Pa; W in m^2\n"
    "(volume per metre of contact length, one side: m^3/m; the area of the\n"
    "worn profile).\n"
    "Dimensionless cases: lengths in R, stresses in pi E*/2, W in R^2.\n"
    "\n"
    "Keys of a case file (SI: units = si only; dim.: dimensionless only):\n";

/* A usage error: what, then the usage of the command (USAGE: all). */
static int usage_error(const char *what, const char *usage) {
  fprintf(stderr, "fretwear: %s\n%s", what, usage);
  return EXIT_USAGE;
}

/* OpenBLAS reads OPENBLAS_NUM_THREADS when it is loaded, before main runs:
 * if it is unset, set it and start this program again. The new image finds
 * the variable set, so this happens at most once. */
static void single_threaded_blas(char **argv) {
  if (getenv("OPENBLAS_NUM_THREADS") != NULL)
    return;
  if (setenv("OPENBLAS_NUM_THREADS", "1", 0) != 0 ||
      getenv("OPENBLAS_NUM_THREADS") == NULL)
    return;
  execv("/proc/self/exe", argv);
  /* exec failed: carry on with whatever threading OpenBLAS chose */
}

/* ------------------------------------------------------------ table */

/* The sorted union of the report lists of the cases; NULL if out of
 * memory. */
static double *report_union(const case_file *cf, size_t n_cases, size_t *n) {
  size_t total = 0, i, k;
  double *all;
  for (i = 0; i < n_cases; i++)
    total += cf[i].n_report;
  all = malloc((total > 0 ? total : 1) * sizeof *all);
  if (all == NULL)
    return NULL;
  for (i = 0, total = 0; i < n_cases; i++)
    for (k = 0; k < cf[i].n_report; k++)
      all[total++] = cf[i].report[k];
  sort_doubles(all, total);
  for (i = 0, k = 0; i < total; i++)
    if (k == 0 || all[i] != all[k - 1])
      all[k++] = all[i];
  *n = k;
  return all;
}

/* Whether any case reports the end of the running-in. */
static int any_steady(const case_file *cf, size_t n_cases) {
  size_t i;
  for (i = 0; i < n_cases; i++)
    if (cf[i].report_steady)
      return 1;
  return 0;
}

static void print_header(const double *cols, size_t n_cols, int steady) {
  char label[32];
  size_t j;
  printf("| case | a(0) | c* |");
  for (j = 0; j < n_cols; j++) {
    number_format_cycles(label, sizeof label, cols[j]);
    printf(" a(%s) | (1-gamma)W(%s) |", label, label);
  }
  if (steady)
    printf(" N_steady | a(steady) | (1-gamma)W(steady) |");
  printf(" a_inf | (1-gamma)W_inf | err a | err (1-gamma)W | units |\n"
         "|:---|---:|---:|");
  for (j = 0; j < n_cols + (steady ? 1 : 0); j++)
    printf("---:|---:|");
  if (steady)
    printf("---:|");
  printf("---:|---:|---:|---:|:---|\n");
}

/* The largest error estimate of result k over the records. */
static double max_error(const case_file *cf, const run_result *res,
                        size_t k) {
  double e = 0.0;
  size_t i;
  for (i = 0; i < res->n_history; i++) {
    double v = run_record_error(cf, &res->history[i], k);
    if (v > e)
      e = v;
  }
  return e;
}

/* The N at which nodes = auto chose the mesh: the last report N. */
static double auto_N(const case_file *cf) {
  return cf->n_report > 0 ? cf->report[cf->n_report - 1] : 0.0;
}

/* A number cell in fmt; 0 as "0" in every column, so that a zero (Kw = 0,
 * nothing wears) reads the same in W's and in the errors'. */
/* A cell of the table: 0, or v in fmt (%#.5g keeps 5 significant digits,
 * 1.0000e+05, without the point it leaves after a whole number: 38089). */
static void print_cell(const char *fmt, double v) {
  char text[64];
  if (v == 0) {
    printf(" 0 |");
    return;
  }
  snprintf(text, sizeof text, fmt, v);
  size_t n = strlen(text);
  if (n > 0 && text[n - 1] == '.')
    text[n - 1] = '\0';
  printf(" %s |", text);
}

static void print_row(const char *name, const case_file *cf,
                      const run_result *res, const double *cols,
                      size_t n_cols, int steady) {
  size_t j, k = 0;
  printf("| %s |", name);
  print_cell("%#.5g", res->a0);
  print_cell("%#.5g", res->c_star);
  for (j = 0; j < n_cols; j++) {
    while (k < cf->n_report && cf->report[k] < cols[j])
      k++;
    if (k < cf->n_report && cf->report[k] == cols[j]) {
      print_cell("%#.5g", res->history[k + 1].a);
      print_cell("%#.5g", res->history[k + 1].W_removed);
    } else {
      printf(" | |");
    }
  }
  if (steady && cf->report_steady) {
    const run_record *h = res->history;
    while (h->kind != RECORD_STEADY) /* the last report's, or after it */
      h++;
    print_cell("%#.5g", res->N_steady);
    print_cell("%#.5g", h->a);
    print_cell("%#.5g", h->W_removed);
  } else if (steady) {
    printf(" | | |");
  }
  print_cell("%#.5g", res->a_inf);
  print_cell("%#.5g", res->W_removed_inf);
  print_cell("%.1e", max_error(cf, res, 0));
  print_cell("%.1e", max_error(cf, res, 2));
  printf(" %s, ",
         cf->units == FW_UNITS_SI ? "lengths m, W m^2" : "lengths R, W R^2");
  if (cf->nodes_auto)
    printf("err: stepping + mesh");
  else if (cf->mesh_error)
    printf("err: stepping + mesh, n = %.0f", res->nodes);
  else
    printf("err: stepping only, n = %.0f, not the mesh's error (mesh_error "
           "= yes adds it)", res->nodes);
  if (cf->nodes_auto) {
    char label[32];
    number_format_cycles(label, sizeof label, auto_N(cf));
    printf(", nodes = auto: n = %.0f (mesh_tol = %g at N = %s)", res->nodes,
           cf->mesh_tol, label);
  }
  printf(" |\n");
}

/* The warnings of the cases under the table, each with its case. */
static void print_warnings(char *const *names, char *const *warnings,
                           size_t n_cases) {
  size_t i;
  int any = 0;
  for (i = 0; i < n_cases; i++) {
    const char *at = warnings[i];
    while (at != NULL && *at != '\0') {
      size_t len = strcspn(at, "\n");
      if (!any)
        printf("\nwarnings:\n");
      any = 1;
      printf("- %s: %.*s\n", names[i], (int)len, at);
      at += len + (at[len] == '\n');
    }
  }
}

/* The Markdown table of the cases that ran, named as table_names names
 * them; -1 if out of memory. */
static int print_table(const case_file *cf, const run_result *res,
                       char *const *warnings, size_t n_cases) {
  size_t n_cols = 0, i;
  double *cols = report_union(cf, n_cases, &n_cols);
  char **names = table_names(cf, n_cases);
  int steady = any_steady(cf, n_cases);
  if (cols == NULL || names == NULL) {
    free(cols);
    table_names_free(names, n_cases);
    return -1;
  }
  print_header(cols, n_cols, steady);
  for (i = 0; i < n_cases; i++)
    print_row(names[i], &cf[i], &res[i], cols, n_cols, steady);
  print_warnings(names, warnings, n_cases);
  free(cols);
  table_names_free(names, n_cases);
  return fflush(stdout) == 0 ? 0 : -1;
}

/* ------------------------------------------------------------ commands */

/* The lines "fretwear: PATH: warning: WHAT" of buf as "WHAT" lines; NULL
 * if there are none or out of memory. */
static char *warning_lines(const char *buf) {
  size_t cap = buf != NULL ? strlen(buf) + 1 : 0, n = 0;
  char *out = cap > 1 ? malloc(cap) : NULL;
  const char *at = buf;
  if (out == NULL)
    return NULL;
  while (*at != '\0') {
    size_t len = strcspn(at, "\n");
    const char *what = strstr(at, ": warning: ");
    if (what != NULL && what < at + len) {
      what += strlen(": warning: ");
      memcpy(out + n, what, (size_t)(at + len - what));
      n += (size_t)(at + len - what);
      out[n++] = '\n';
    }
    at += len + (at[len] == '\n');
  }
  out[n] = '\0';
  return out;
}

/* The warnings of a case once its contact is known (run_options'
 * on_contact): to stderr and to mem (if not NULL); with strict, any of them
 * stops the run. */
typedef struct {
  const char *path;
  const case_file *cf;
  FILE *mem;
  int strict, refused; /* refused: stopped by strict */
  double slip; /* a(0) - c* once the contact is known, NaN before */
} contact_check;

static int check_contact(void *ctx, double a0, double c_star, char *err,
                         size_t errlen) {
  contact_check *k = ctx;
  k->slip = a0 - c_star;
  int n = plausibility_warn_contact(k->path, k->cf, a0, c_star, stderr);
  if (k->mem != NULL)
    plausibility_warn_contact(k->path, k->cf, a0, c_star, k->mem);
  if (k->strict && n > 0) {
    plausibility_refusal(n, 0, err, errlen);
    k->refused = 1;
    return -1;
  }
  return 0;
}

/* Read and run one case file; on failure print why and return nonzero.
 * Its warnings go to stderr as they come and, if warnings is not NULL, to
 * *warnings (warning_lines; free it); with strict, a warning refuses the
 * case before its run. */
static int run_file(const char *path, const run_options *opt, int strict,
                    case_file *cf, run_result *res, char **warnings,
                    run_outputs *o) {
  char err[4 * CLI_ERR_LEN] = ""; /* room for table_hint and the hints */
  char *buf = NULL;
  size_t len = 0;
  FILE *mem = NULL;
  run_options ro = *opt;
  contact_check check = {path, cf, NULL, strict, 0, NAN};
  fatigue_section fatigue;
  int n_warned;
  if (warnings != NULL)
    *warnings = NULL;
  if (case_file_read(path, cf, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    return EXIT_REFUSED;
  }
  /* [fatigue] as fretwear fatigue checks it, though run does not use it */
  if (fatigue_section_read(path, cf, &fatigue, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    case_file_free(cf);
    return EXIT_REFUSED;
  }
  case_file_notes(cf, stderr);
  n_warned = plausibility_warn_inputs(path, cf, stderr);
  if (strict && n_warned > 0) { /* before any output is made */
    plausibility_refusal(n_warned, 0, err, sizeof err);
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    case_file_free(cf);
    return EXIT_REFUSED;
  }
  if (o != NULL && run_outputs_open(o, path, cf, opt, &ro.csv_dir) != 0) {
    case_file_free(cf);
    return EXIT_REFUSED;
  }
  interrupt_who(path);
  if (warnings != NULL)
    mem = open_memstream(&buf, &len);
  if (mem != NULL)
    plausibility_warn_inputs(path, cf, mem);
  check.mem = mem;
  ro.on_contact = check_contact;
  ro.ctx = &check;
  if (check.refused || run_case(cf, &ro, res, err, sizeof err) != 0) {
    if (!check.refused && !interrupt_caught()) {
      plausibility_derived_refusal(cf, err, sizeof err);
      case_file_locate(cf, err, sizeof err);
      plausibility_mesh_hint(cf, err, sizeof err);
      plausibility_stepping_hint(cf, err, sizeof err);
      table_hint(cf, check.slip, err, sizeof err);
    }
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    /* a case refused (by the library, or failing before its first
     * report N) says only why, as every other refusal: nothing of it is
     * written, and its directories are removed at exit */
    if (!check.refused && o != NULL &&
        (res->n_history > 0 || interrupt_caught()) &&
        (o->json != NULL || o->history != NULL || opt->csv_dir != NULL))
      run_outputs_failed(o, path, cf, res, opt, err);
    run_result_free(res);
    case_file_free(cf);
    if (mem != NULL)
      fclose(mem);
    free(buf);
    return EXIT_REFUSED;
  }
  if (cf->nodes_auto) {
    char label[32];
    number_format_cycles(label, sizeof label, auto_N(cf));
    fprintf(stderr, "fretwear: %s: nodes = auto chose n = %.0f (mesh_tol = "
            "%g at N = %s)\n", path, res->nodes, cf->mesh_tol, label);
  }
  if (mem != NULL && fclose(mem) == 0)
    *warnings = warning_lines(buf);
  free(buf);
  return 0;
}

/* "--name VALUE" or "--name=VALUE" at argv[*i]; 1 if it matched. */
static int option_value(int argc, char **argv, int *i, const char *name,
                        const char **value) {
  size_t len = strlen(name);
  if (strncmp(argv[*i], name, len) != 0)
    return 0;
  if (argv[*i][len] == '=') {
    *value = argv[*i] + len + 1;
    return 1;
  }
  if (argv[*i][len] != '\0')
    return 0;
  *value = *i + 1 < argc ? argv[++*i] : NULL;
  return 1;
}

static int is_help(const char *arg) {
  return strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0;
}

static int finish_run(const char *path, run_outputs *o,
                      const run_options *opt, case_file *cf, run_result *res,
                      char *warnings) {
  char err[CLI_ERR_LEN] = "";
  int rc = 0;
  if (opt->csv_dir != NULL &&
      run_outputs_keep_profiles(o, path, cf, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    rc = EXIT_REFUSED;
  }
  if (rc == 0 && o->json != NULL &&
      (summary_write_json(cf, res, warnings, o->json_out.fp) != 0 ||
       out_commit(&o->json_out, err, sizeof err) != 0)) {
    fprintf(stderr, "fretwear: %s: %s\n", path,
            err[0] ? err : "out of memory writing the JSON summary");
    rc = EXIT_REFUSED;
  }
  if (rc == 0 && o->history != NULL) {
    summary_write_history(cf, res, o->history_out.fp);
    if (out_commit(&o->history_out, err, sizeof err) != 0) {
      fprintf(stderr, "fretwear: %s: %s\n", path, err);
      rc = EXIT_REFUSED;
    }
  }
  if (rc == 0)
    run_outputs_written(o, path, cf, res, opt);
  if (rc == 0 && (o->json == NULL || strcmp(o->json, "-") != 0) &&
      (o->history == NULL || strcmp(o->history, "-") != 0) &&
      print_table(cf, res, &warnings, 1) != 0) {
    fprintf(stderr, "fretwear: %s: cannot print the table\n", path);
    rc = EXIT_REFUSED;
  }
  run_outputs_close(o);
  run_result_free(res);
  case_file_free(cf);
  free(warnings);
  return rc;
}

static int cmd_run(int argc, char **argv) {
  const char *path = NULL;
  run_outputs o;
  run_options opt = {NULL, 0, NULL, NULL};
  case_file cf;
  run_result res;
  char *warnings = NULL;
  int i, rc, forced = 0, strict = 0;
  memset(&o, 0, sizeof o);
  for (i = 2; i < argc; i++) {
    if (is_help(argv[i])) {
      printf("%s%s", RUN_USAGE, RUN_HELP);
      keys_print_help(stdout);
      return 0;
    } else if (option_value(argc, argv, &i, "--json", &o.json)) {
      if (o.json == NULL || o.json[0] == '\0')
        return usage_error("--json needs a file name", RUN_USAGE);
    } else if (option_value(argc, argv, &i, "--history", &o.history)) {
      if (o.history == NULL || o.history[0] == '\0')
        return usage_error("--history needs a file name", RUN_USAGE);
    } else if (option_value(argc, argv, &i, "--csv-dir", &opt.csv_dir)) {
      if (opt.csv_dir == NULL || opt.csv_dir[0] == '\0')
        return usage_error("--csv-dir needs a directory", RUN_USAGE);
    } else if (strcmp(argv[i], "--progress") == 0) {
      forced = 1;
    } else if (strcmp(argv[i], "--strict") == 0) {
      strict = 1;
    } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
      static const char *const RUN_OPTIONS[] = {
          "--json", "--history", "--csv-dir", "--progress", "--strict",
          "--help", NULL};
      option_unknown(stderr, NULL, argv[i], RUN_OPTIONS);
      fputs(RUN_USAGE, stderr);
      return EXIT_USAGE;
    } else if (path != NULL) {
      return usage_error("run takes one case file (use `fretwear table` for "
                         "several)", RUN_USAGE);
    } else {
      path = argv[i];
    }
  }
  if (path == NULL)
    return usage_error("run needs a case file", RUN_USAGE);
  if (o.json != NULL && o.history != NULL && strcmp(o.json, "-") == 0 &&
      strcmp(o.history, "-") == 0) {
    fprintf(stderr, "fretwear: run: --json - and --history -: only one "
            "output can go to stdout (\"-\"); give the other a file name\n%s",
            RUN_USAGE);
    return EXIT_USAGE;
  }
  opt.progress = forced ? 2 : isatty(2);
  rc = run_file(path, &opt, strict, &cf, &res, &warnings, &o);
  if (rc != 0) {
    run_outputs_close(&o);
    return rc;
  }
  return finish_run(path, &o, &opt, &cf, &res, warnings);
}

/* Run every case; the table shows those that ran. */
static int cmd_table(int argc, char **argv) {
  size_t n = 0, done = 0, i;
  run_options opt = {NULL, 0, NULL, NULL};
  case_file *cf;
  run_result *res;
  char **warnings;
  const char **files = calloc((size_t)argc, sizeof *files);
  int rc = 0, strict = 0, a;
  if (files == NULL) {
    fprintf(stderr, "fretwear: out of memory\n");
    return EXIT_REFUSED;
  }
  for (a = 2; a < argc; a++) {
    if (is_help(argv[a]) && argc == 3) {
      printf("%s%s", TABLE_USAGE, TABLE_HELP);
      free(files);
      return 0;
    }
    if (strcmp(argv[a], "--strict") == 0) {
      strict = 1;
    } else if (argv[a][0] == '-') {
      free(files);
      return usage_error("table takes no options but --strict", TABLE_USAGE);
    } else {
      files[n++] = argv[a];
    }
  }
  if (n == 0) {
    free(files);
    return usage_error("table needs case files", TABLE_USAGE);
  }
  cf = calloc(n, sizeof *cf);
  res = calloc(n, sizeof *res);
  warnings = calloc(n, sizeof *warnings);
  if (cf == NULL || res == NULL || warnings == NULL) {
    free(cf);
    free(res);
    free(warnings);
    free(files);
    fprintf(stderr, "fretwear: out of memory\n");
    return EXIT_REFUSED;
  }
  opt.progress = isatty(2);
  for (i = 0; i < n && !interrupt_caught(); i++) {
    if (run_file(files[i], &opt, strict, &cf[done], &res[done],
                 &warnings[done], NULL) != 0)
      rc = EXIT_REFUSED;
    else
      done++;
  }
  if (done > 0 && print_table(cf, res, warnings, done) != 0) {
    fprintf(stderr, "fretwear: cannot print the table\n");
    rc = EXIT_REFUSED;
  }
  for (i = 0; i < done; i++) {
    run_result_free(&res[i]);
    case_file_free(&cf[i]);
    free(warnings[i]);
  }
  free(warnings);
  free(res);
  free(cf);
  free(files);
  return rc;
}

static int cmd_init(int argc, char **argv) {
  const char *text;
  if (argc == 3 && is_help(argv[2])) {
    printf("%s\nPrints a commented case file that runs as it is.\n",
           INIT_USAGE);
    return 0;
  }
  if (argc != 3)
    return usage_error("init needs one unit system: si or dimensionless",
                       INIT_USAGE);
  text = init_template(argv[2]);
  if (text == NULL) {
    fprintf(stderr, "fretwear: init '%s': expected si or dimensionless\n%s",
            argv[2], INIT_USAGE);
    return EXIT_USAGE;
  }
  fputs(text, stdout);
  return fflush(stdout) == 0 ? 0 : EXIT_REFUSED;
}

static int cmd_plot(int argc, char **argv) {
  const char **files = calloc((size_t)argc, sizeof *files);
  const char *v;
  plot_options po = {NULL, -1, 0.0, NAN, NAN};
  char err[CLI_ERR_LEN] = "";
  size_t n = 0;
  int i, rc = 0;
  if (files == NULL) {
    fprintf(stderr, "fretwear: out of memory\n");
    return EXIT_REFUSED;
  }
  for (i = 2; i < argc && rc == 0; i++) {
    if (is_help(argv[i])) {
      printf("%s\n"
             "PNG plots with gnuplot of the CSV files of fretwear run:\n"
             "a history CSV (--history) gives PREFIX-history.png, a(N) and\n"
             "(1-gamma)W(N) against N; profile CSVs (--csv-dir) give\n"
             "PREFIX-profiles.png, p(x) and q(x) above, s(x) and w(x)\n"
             "below, one line per file.\n"
             "Without --out the plots are named after their files: DIR/h.csv\n"
             "gives DIR/h.png, DIR/case_N0.csv, ... give DIR/case-profiles.png\n"
             "(files of two cases: DIR/a+b-profiles.png). Missing directories\n"
             "of PREFIX are made; a PREFIX's extension is left out (--out\n"
             "x.png: x-history.png). The history of a run that failed or was\n"
             "interrupted is marked partial in the title.\n"
             "--units: the case's unit system, for the units on the axes\n"
             "  (si: x and a in mm, p and q in MPa, s and w in um, W in um^2 =\n"
             "  um^3/um; dimensionless: lengths in R, p in pi E*/2, q in\n"
             "  pi mu E*/2, s in mu R, W in R^2); without it the axes say\n"
             "  'case units' (the CSV files do not say).\n"
             "--p-max: the top of the pressure axis, in the case's stress\n"
             "  unit (Pa in SI cases, not the axis's MPa: 500 MPa is\n"
             "  --p-max 5e8); by default 1.2 x the 99th percentile of the\n"
             "  pressures plotted, so that the singular peaks at sharp edges\n"
             "  do not flatten the rest (the axis label then says 'peaks\n"
             "  above cut off', if any pressure is above the top). The shear\n"
             "  axis is cut the same way, at 1.2 x the 99th percentile of q.\n"
             "--x-range XMIN:XMAX: the x range of the profile plot, in the\n"
             "  unit of x (m in SI cases, not the axis's mm; R in\n"
             "  dimensionless ones), e.g. a slip zone: --x-range\n"
             "  0.0021:0.0025; by default 1.2 times the widest contact of\n"
             "  the files, either side of the centre.\n"
             "The legend names each profile by its N (N = 1e6, N = inf,\n"
             "steady state; with the case's name when the files are of\n"
             "several).\n"
             "The N = 0 profile is dashed. The title names the case.\n",
             PLOT_USAGE);
      free(files);
      return 0;
    } else if (option_value(argc, argv, &i, "--out", &po.prefix)) {
      if (po.prefix == NULL || po.prefix[0] == '\0')
        rc = usage_error("--out needs a prefix", PLOT_USAGE);
    } else if (option_value(argc, argv, &i, "--units", &v)) {
      if (v != NULL && strcasecmp(v, "si") == 0)
        po.units = FW_UNITS_SI;
      else if (v != NULL && strcasecmp(v, "dimensionless") == 0)
        po.units = FW_UNITS_DIMENSIONLESS;
      else
        rc = usage_error("--units needs si or dimensionless", PLOT_USAGE);
    } else if (option_value(argc, argv, &i, "--p-max", &v)) {
      char *end = NULL;
      po.p_max = v != NULL ? strtod(v, &end) : 0.0;
      if (v == NULL || end == v || *end != '\0' || !(po.p_max > 0) ||
          !isfinite(po.p_max))
        rc = usage_error("--p-max needs a pressure > 0", PLOT_USAGE);
    } else if (option_value(argc, argv, &i, "--x-range", &v)) {
      char *mid = NULL, *end = NULL;
      po.x_min = v != NULL ? strtod(v, &mid) : NAN;
      po.x_max = mid != NULL && mid != v && *mid == ':'
                     ? strtod(mid + 1, &end) : NAN;
      if (end == NULL || end == mid + 1 || *end != '\0' ||
          !isfinite(po.x_min) || !isfinite(po.x_max) ||
          !(po.x_max > po.x_min))
        rc = usage_error("--x-range needs XMIN:XMAX, XMIN < XMAX, in the "
                         "unit of x (m in SI cases, R in dimensionless "
                         "ones), e.g. --x-range 0.0015:0.0025",
                         PLOT_USAGE);
    } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
      static const char *const PLOT_OPTIONS[] = {
          "--out", "--units", "--p-max", "--x-range", "--help", NULL};
      option_unknown(stderr, NULL, argv[i], PLOT_OPTIONS);
      fputs(PLOT_USAGE, stderr);
      rc = EXIT_USAGE;
    } else {
      files[n++] = argv[i];
    }
  }
  if (rc == 0 && n == 0)
    rc = usage_error("plot needs CSV files (from run --history, --csv-dir)", PLOT_USAGE);
  if (rc == 0 && plot_files(files, n, &po, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: plot: %s\n", err);
    rc = EXIT_REFUSED;
  }
  free(files);
  return rc;
}

static int cmd_version(int argc, char **argv) {
  (void)argc;
  (void)argv;
  printf("fretwear %s (library %s)\n", FW_VERSION_STRING,
         fw_version_string());
  return 0;
}

static int cmd_help(int argc, char **argv) {
  (void)argc;
  (void)argv;
  printf("%s%s\nKeys of a case file (SI: units = si only; dim.: "
         "dimensionless only):\n", USAGE, HELP);
  keys_print_help(stdout);
  return 0;
}

/* The commands; one more is one more row. */
static const struct {
  const char *name;
  int (*run)(int argc, char **argv);
} COMMANDS[] = {
    {"run", cmd_run},         {"table", cmd_table},
    {"init", cmd_init},       {"plot", cmd_plot},
    {"stress", cmd_stress},   {"fatigue", cmd_fatigue},
    {"--version", cmd_version}, {"--help", cmd_help},
    {"-h", cmd_help},
};

int main(int argc, char **argv) {
  size_t i;
  single_threaded_blas(argv);
  interrupt_install();
  if (argc < 2)
    return usage_error("no command", USAGE);
  for (i = 0; i < sizeof COMMANDS / sizeof COMMANDS[0]; i++)
    if (strcmp(argv[1], COMMANDS[i].name) == 0)
      return interrupt_status(COMMANDS[i].run(argc, argv));
  static const char *const NAMES[] = {"run",    "table",   "init", "plot",
                                      "stress", "fatigue", NULL};
  const char *best = option_nearest(argv[1], NAMES);
  fprintf(stderr, "fretwear: unknown command '%s'", argv[1]);
  if (best != NULL)
    fprintf(stderr, " (did you mean %s?)", best);
  fprintf(stderr, "\n%s", USAGE);
  return EXIT_USAGE;
}
