/*
 * fretwear: the command-line tool of the fretwear library.
 *
 *   fretwear run CASE.ini [--json SUMMARY.json] [--csv-dir DIR]
 *   fretwear table CASE.ini...
 *   fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv [--instants M]
 *   fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv
 *   fretwear --version | --help
 *
 * Exit status: 0 success, 1 a case was refused or failed, 2 usage error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case_file.h"
#include "fretwear.h"
#include "run.h"
#include "stress_cmd.h"

enum { EXIT_REFUSED = 1, EXIT_USAGE = 2 };

static const char USAGE[] =
    "usage: fretwear run CASE.ini [--json SUMMARY.json] [--csv-dir DIR]\n"
    "       fretwear table CASE.ini...\n"
    "       fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv "
    "[--instants M]\n"
    "       fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv\n"
    "       fretwear --version | --help\n";

static const char HELP[] =
    "\n"
    "Fretting wear of a partial-slip contact (flat punch with rounded edges).\n"
    "\n"
    "run     runs one case file through its [solver] report list. Prints the\n"
    "        table row of the case on stdout (unless --json -).\n"
    "        --json FILE     JSON summary with the history (\"-\": stdout)\n"
    "        --csv-dir DIR   profiles DIR/<case>_N<N>.csv at N = 0 and at\n"
    "                        every report N (DIR is made if missing)\n"
    "table   runs every case file and prints a Markdown table, one row per\n"
    "        case: a(0), c*, a(N) and (1-gamma)W(N) at each report N, a_inf,\n"
    "        (1-gamma)W_inf, in each case's units.\n"
    "stress  runs the case to N (0: unworn, inf: the asymptote) and writes the\n"
    "        stresses at the points x,z of POINTS.csv over the load cycle, M\n"
    "        instants (default 21) per branch: x,z,branch,Q,sxx,szz,sxz,syy.\n"
    "fatigue the same to N, then SWT, Findley and Fatemi-Socie with their\n"
    "        critical planes at each point (constants from [fatigue]).\n"
    "\n"
    "OPENBLAS_NUM_THREADS is set to 1 unless it is set already (small solves\n"
    "are much faster single-threaded).\n";

static int usage_error(const char *what) {
  fprintf(stderr, "fretwear: %s\n%s", what, USAGE);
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

/* "1e3" for 1000, "200" for 200, "15e3" for 15000. */
static void format_cycles(char *buf, size_t cap, double N) {
  double m = N;
  int k = 0;
  while (m >= 10.0 && fmod(m, 10.0) == 0.0) {
    m /= 10.0;
    k++;
  }
  if (k >= 3)
    snprintf(buf, cap, "%.0fe%d", m, k);
  else
    snprintf(buf, cap, "%.0f", N);
}

static int compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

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
  qsort(all, total, sizeof *all, compare_doubles);
  for (i = 0, k = 0; i < total; i++)
    if (k == 0 || all[i] != all[k - 1])
      all[k++] = all[i];
  *n = k;
  return all;
}

static void print_header(const double *cols, size_t n_cols) {
  char label[32];
  size_t j;
  printf("| case | a(0) | c* |");
  for (j = 0; j < n_cols; j++) {
    format_cycles(label, sizeof label, cols[j]);
    printf(" a(%s) | (1-gamma)W(%s) |", label, label);
  }
  printf(" a_inf | (1-gamma)W_inf |\n|:---|---:|---:|");
  for (j = 0; j < n_cols; j++)
    printf("---:|---:|");
  printf("---:|---:|\n");
}

static void print_row(const case_file *cf, const run_result *res,
                      const double *cols, size_t n_cols) {
  size_t j, k = 0;
  printf("| %s | %#.5g | %#.5g |", cf->name, res->a0, res->c_star);
  for (j = 0; j < n_cols; j++) {
    while (k < cf->n_report && cf->report[k] < cols[j])
      k++;
    if (k < cf->n_report && cf->report[k] == cols[j])
      printf(" %#.5g | %#.5g |", res->history[k + 1].a,
             res->history[k + 1].W_removed);
    else
      printf(" | |");
  }
  printf(" %#.5g | %#.5g |\n", res->a_inf, res->W_removed_inf);
}

/* The Markdown table of the cases that ran; -1 if out of memory. */
static int print_table(const case_file *cf, const run_result *res,
                       size_t n_cases) {
  size_t n_cols = 0, i;
  double *cols = report_union(cf, n_cases, &n_cols);
  if (cols == NULL)
    return -1;
  print_header(cols, n_cols);
  for (i = 0; i < n_cases; i++)
    print_row(&cf[i], &res[i], cols, n_cols);
  free(cols);
  return fflush(stdout) == 0 ? 0 : -1;
}

/* ------------------------------------------------------------ commands */

/* Read and run one case file; on failure print why and return nonzero. */
static int run_file(const char *path, const run_options *opt, case_file *cf,
                    run_result *res) {
  char err[CLI_ERR_LEN] = "";
  if (case_file_read(path, cf, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    return EXIT_REFUSED;
  }
  if (run_case(cf, opt, res, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    case_file_free(cf);
    return EXIT_REFUSED;
  }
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

static int finish_run(const char *path, const char *json, case_file *cf,
                      run_result *res) {
  char err[CLI_ERR_LEN] = "";
  int rc = 0;
  if (json != NULL && run_write_json(cf, res, json, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", path, err);
    rc = EXIT_REFUSED;
  }
  if (rc == 0 && (json == NULL || strcmp(json, "-") != 0) &&
      print_table(cf, res, 1) != 0) {
    fprintf(stderr, "fretwear: %s: cannot print the table\n", path);
    rc = EXIT_REFUSED;
  }
  run_result_free(res);
  case_file_free(cf);
  return rc;
}

static int cmd_run(int argc, char **argv) {
  const char *path = NULL, *json = NULL;
  run_options opt = {NULL, 0};
  case_file cf;
  run_result res;
  int i, rc;
  for (i = 2; i < argc; i++) {
    if (option_value(argc, argv, &i, "--json", &json)) {
      if (json == NULL || json[0] == '\0')
        return usage_error("--json needs a file name");
    } else if (option_value(argc, argv, &i, "--csv-dir", &opt.csv_dir)) {
      if (opt.csv_dir == NULL || opt.csv_dir[0] == '\0')
        return usage_error("--csv-dir needs a directory");
    } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
      fprintf(stderr, "fretwear: unknown option %s\n%s", argv[i], USAGE);
      return EXIT_USAGE;
    } else if (path != NULL) {
      return usage_error("run takes one case file");
    } else {
      path = argv[i];
    }
  }
  if (path == NULL)
    return usage_error("run needs a case file");
  opt.progress = isatty(2);
  rc = run_file(path, &opt, &cf, &res);
  return rc != 0 ? rc : finish_run(path, json, &cf, &res);
}

/* Run every case; the table shows those that ran. */
static int cmd_table(int argc, char **argv) {
  size_t n = argc > 2 ? (size_t)(argc - 2) : 0, done = 0, i;
  run_options opt = {NULL, 0};
  case_file *cf;
  run_result *res;
  int rc = 0;
  if (n == 0)
    return usage_error("table needs case files");
  for (i = 0; i < n; i++)
    if (argv[i + 2][0] == '-')
      return usage_error("table takes no options");
  cf = calloc(n, sizeof *cf);
  res = calloc(n, sizeof *res);
  if (cf == NULL || res == NULL) {
    free(cf);
    free(res);
    fprintf(stderr, "fretwear: out of memory\n");
    return EXIT_REFUSED;
  }
  opt.progress = isatty(2);
  for (i = 0; i < n; i++) {
    if (run_file(argv[i + 2], &opt, &cf[done], &res[done]) != 0)
      rc = EXIT_REFUSED;
    else
      done++;
  }
  if (done > 0 && print_table(cf, res, done) != 0) {
    fprintf(stderr, "fretwear: cannot print the table\n");
    rc = EXIT_REFUSED;
  }
  for (i = 0; i < done; i++) {
    run_result_free(&res[i]);
    case_file_free(&cf[i]);
  }
  free(res);
  free(cf);
  return rc;
}

int main(int argc, char **argv) {
  single_threaded_blas(argv);
  if (argc < 2)
    return usage_error("no command");
  if (strcmp(argv[1], "run") == 0)
    return cmd_run(argc, argv);
  if (strcmp(argv[1], "table") == 0)
    return cmd_table(argc, argv);
  if (strcmp(argv[1], "stress") == 0)
    return cmd_stress(argc, argv);
  if (strcmp(argv[1], "fatigue") == 0)
    return cmd_fatigue(argc, argv);
  if (strcmp(argv[1], "--version") == 0) {
    printf("fretwear %s (library %s)\n", FW_VERSION_STRING,
           fw_version_string());
    return 0;
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    printf("%s%s", USAGE, HELP);
    return 0;
  }
  fprintf(stderr, "fretwear: unknown command '%s'\n%s", argv[1], USAGE);
  return EXIT_USAGE;
}
