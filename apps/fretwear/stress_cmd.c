/*
 * fretwear stress / fretwear fatigue: a case file run to N, then the
 * stresses below the surface over the load cycle, or the fatigue
 * parameters, at the points of a CSV file (header x,z; the case's length
 * unit). The constants come from the case file's [fatigue] section:
 *   nu         Poisson's ratio, dimensionless cases only (SI: [case] nu)
 *   k_findley  Findley's constant (fatigue)
 *   k_fs       Fatemi-Socie's constant, with sigma_y (fatigue)
 *   sigma_y    yield stress, in the case's stress unit (fatigue)
 *   L          critical distance, in the case's length unit (optional:
 *              then the point- and line-method averages straight down
 *              from each point are further columns of fretwear fatigue)
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "byte_order_mark.h"
#include "case_file.h"
#include "fatigue_section.h"
#include "fretwear.h"
#include "interrupt.h"
#include "number_format.h"
#include "option_nearest.h"
#include "output.h"
#include "output_clash.h"
#include "output_foreign.h"
#include "plausibility.h"
#include "profile_input.h"
#include "run.h"
#include "stress_cmd.h"
#include "table_hint.h"

enum { EXIT_REFUSED = 1, EXIT_USAGE = 2 };

#define DEFAULT_INSTANTS 21

/* ------------------------------------------------------------ [fatigue] */

/* Read [fatigue] and settle nu (SI: from [case]); 0 or -1 with err. */
static int read_fatigue(const char *path, const case_file *cf,
                        fatigue_section *fs, char *err, size_t errlen) {
  if (fatigue_section_read(path, cf, fs, err, errlen) != 0)
    return -1;
  if (cf->units == FW_UNITS_SI) {
    fw_params_get(cf->prm, FW_NU, &fs->nu);
  } else if (isnan(fs->nu)) {
    snprintf(err, errlen,
             "[fatigue] nu is missing: the stresses (sigma_yy) and strains "
             "of a dimensionless case need Poisson's ratio: add to [fatigue] "
             "a line such as nu = 0.3");
    return -1;
  }
  return 0;
}

/* ------------------------------------------------------------ points */

/* The first line of the points file that is not blank or a '#' comment
 * must be the header: the names x and z, separated by a comma, a
 * semicolon (blanks around it allowed) or by blanks or tabs. 0, or -1
 * with err (si: the case's length unit is m, else R). */
static int check_header(const char *path, int si, char *err, size_t errlen) {
  FILE *fp = fopen(path, "r");
  char line[512];
  int ln = 0;
  if (fp == NULL) {
    snprintf(err, errlen, "--points %s: cannot open: %s", path,
             strerror(errno));
    return -1;
  }
  if (utf16_byte_order_mark(fp)) {
    fclose(fp);
    snprintf(err, errlen, "%s: " UTF16_TEXT, path);
    return -1;
  }
  skip_byte_order_mark(fp);
  while (fgets(line, sizeof line, fp) != NULL) {
    char *s = line, *name[3] = {NULL, NULL, NULL}, *save = NULL;
    int k;
    ln++;
    while (isspace((unsigned char)*s)) s++;
    if (line_is_blank(s) || *s == '#') continue;
    fclose(fp);
    for (k = 0; k < 3; k++)
      if ((name[k] = strtok_r(k == 0 ? s : NULL, " \t,;\r\n", &save)) == NULL)
        break;
    if (k == 2 && strcmp(name[0], "x") == 0 && strcmp(name[1], "z") == 0)
      return 0;
    snprintf(err, errlen, "%s, line %d: the header must be x,z (x and z "
             "separated by a comma, a semicolon, blanks or a tab; the column "
             "x first; no unit in the header: x and z are in the case's "
             "length unit, %s)", path, ln, si ? "m" : "R");
    return -1;
  }
  fclose(fp);
  snprintf(err, errlen, "%s: no points (the header x,z, then one point a "
           "line)", path);
  return -1;
}

/* The points (x, z) of a points file: the header x,z, then one point a
 * line, as a profile table (columns separated by commas, tabs or blanks,
 * or by semicolons with decimal commas; '#' comments); z >= 0. 0, or -1 with "FILE, line L: reason" in err. */
static int read_points(const char *path, int si, double **x, double **z,
                       size_t *n, char *err, size_t errlen) {
  number_list px = {0}, pz = {0}, lines = {0};
  struct stat st;
  *x = *z = NULL;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    /* the header and the points are read in two passes */
    snprintf(err, errlen, "--points %s: --points must be a regular file, "
             "not a pipe or a device such as /dev/stdin: write the points "
             "to a file and give its name", path);
    return -1;
  }
  if (check_header(path, si, err, errlen) != 0 ||
      profile_file_read(path, 1, 2, 2, &px, &pz, &lines, err, errlen) != 0)
    goto fail;
  if (px.n == 0) {
    snprintf(err, errlen, "%s: no points after the header x,z", path);
    goto fail;
  }
  for (size_t k = 0; k < pz.n; k++)
    if (pz.v[k] < 0) {
      snprintf(err, errlen, "%s, line %.0f: z = %g: the depth z must be "
               ">= 0 (z is measured into the lower body)", path,
               lines.v[k], pz.v[k]);
      goto fail;
    }
  number_list_free(&lines);
  *x = px.v;
  *z = pz.v;
  *n = px.n;
  return 0;
fail:
  number_list_free(&px);
  number_list_free(&pz);
  number_list_free(&lines);
  return -1;
}

/* ------------------------------------------------------------ options */

typedef struct {
  const char *path, *points, *out;
  double N;
  int has_N;
  int progress; /* --progress: the progress line also off a terminal */
  int strict;   /* --strict: a warning refuses the case */
  long instants;
} cycle_options;

static int usage_line(const char *cmd) {
  fprintf(stderr, "usage: fretwear %s CASE.ini --N N --points POINTS.csv "
          "--out OUT.csv [--instants M] [--progress] [--strict]\n", cmd);
  return EXIT_USAGE;
}

static int usage(const char *cmd, const char *what) {
  fprintf(stderr, "fretwear %s: %s\n", cmd, what);
  return usage_line(cmd);
}

/* "--name VALUE" or "--name=VALUE" at argv[*i]; 1 if it matched. */
static int option_value(int argc, char **argv, int *i, const char *name,
                        const char **value) {
  size_t len = strlen(name);
  if (strncmp(argv[*i], name, len) != 0) return 0;
  if (argv[*i][len] == '=') {
    *value = argv[*i] + len + 1;
    return 1;
  }
  if (argv[*i][len] != '\0') return 0;
  *value = *i + 1 < argc ? argv[++*i] : NULL;
  return 1;
}

static const char STRESS_HELP[] =
    "usage: fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv "
    "[--instants M]\n"
    "       [--progress] [--strict]\n"
    "\n"
    "Runs the case to N cycles (a whole number; 0: the unworn contact; inf:\n"
    "the closed-form asymptote) and writes the stresses at the points of POINTS.csv (header\n"
    "x,z; x along the surface, z >= 0 the depth into the lower body, in the\n"
    "case's length unit) over the load cycle: M instants (default 21) equally\n"
    "spaced in Q on each branch, ends included.\n"
    "OUT.csv: x,z,branch,Q,sxx,szz,sxz,syy; branch unload (Q from +Q* to\n"
    "-Q*) or reload (-Q* to +Q*); Q in the case's load unit (N/m in SI);\n"
    "stresses in its stress unit (Pa in SI), tension positive, plane strain\n"
    "(syy = nu (sxx + szz); nu is an SI case's nu, or [fatigue] nu in a\n"
    "dimensionless case).\n"
    "On a terminal, a run to N longer than 1 s shows a progress line (N,\n"
    "a(N), time) on stderr; --progress shows it also off a terminal.\n"
    "--strict: every warning (a value that looks like a unit slip) refuses\n"
    "the case, exit status 1, nothing written. On success one line on\n"
    "stderr names the file written and its rows.\n";

static const char FATIGUE_HELP[] =
    "usage: fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv\n"
    "       [--instants M] [--progress] [--strict]\n"
    "\n"
    "Runs the case to N cycles (a whole number; 0: the unworn contact; inf:\n"
    "the closed-form asymptote) and evaluates, at each point of POINTS.csv\n"
    "(header x,z), the critical-plane parameters over the load cycle (M\n"
    "instants a branch, default 21, as in stress): Smith-Watson-Topper,\n"
    "Findley and Fatemi-Socie with the angle of their critical plane's\n"
    "normal in degrees [0, 180), and Ruiz's F2 at surface points. Constants from the case file's [fatigue]\n"
    "section: k_findley (Findley), k_fs and sigma_y (Fatemi-Socie; sigma_y\n"
    "in the stress unit, Pa in SI), nu (dimensionless cases), and L (the\n"
    "critical distance, in m in SI: point and line averages; with L each\n"
    "point costs 34 plane searches instead of 1, about 15 times the time).\n"
    "SWT needs no constant; a\n"
    "criterion whose constants are not given is left out: its cells are\n"
    "empty (the columns stay).\n"
    "OUT.csv: x,z,swt,swt_angle_deg,findley,findley_angle_deg,fatemi_socie,\n"
    "fatemi_socie_angle_deg,ruiz[,...the averages with L].\n"
    "Units (SI cases; dimensionless: stress pi E*/2, length R): x, z in m;\n"
    "swt in Pa (stress x strain), findley in Pa, fatemi_socie a\n"
    "dimensionless (shear) strain, ruiz (F2 = sigma_xx q s) in Pa^2 m, the\n"
    "*_angle_deg in degrees; the averages with L in the unit of theirs.\n"
    "With Q_star = 0 (no cycle) swt and fatemi_socie are 0 on every plane:\n"
    "their angle cells are empty.\n"
    "On a terminal, a run to N longer than 1 s shows a progress line (N,\n"
    "a(N), time) on stderr; --progress shows it also off a terminal.\n"
    "--strict: every warning (a value that looks like a unit slip) refuses\n"
    "the case, exit status 1, nothing written. On success one line on\n"
    "stderr names the file written and its rows.\n";

static int is_help_option(const char *arg) {
  return strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0;
}

/* 0: options read; -1: help printed (exit 0); > 0: a usage error. */
static int parse_options(int argc, char **argv, int stress,
                         cycle_options *o) {
  const char *cmd = argv[1], *v;
  memset(o, 0, sizeof *o);
  o->instants = DEFAULT_INSTANTS;
  for (int i = 2; i < argc; i++)
    if (is_help_option(argv[i])) {
      fputs(stress ? STRESS_HELP : FATIGUE_HELP, stdout);
      return -1;
    }
  for (int i = 2; i < argc; i++) {
    if (option_value(argc, argv, &i, "--N", &v)) {
      char *end;
      if (v == NULL) return usage(cmd, "--N needs a cycle count");
      o->N = strtod(v, &end);
      if (end == v || *end != '\0' || !(o->N >= 0) ||
          (isfinite(o->N) && o->N != floor(o->N))) {
        char what[CLI_ERR_LEN];
        snprintf(what, sizeof what, "--N %s: must be a whole number of "
                 "cycles >= 0 (or inf, the asymptotic state)", v);
        return usage(cmd, what);
      }
      if (isfinite(o->N) && o->N > CASE_MAX_N) {
        char what[CLI_ERR_LEN];
        snprintf(what, sizeof what, "--N %s: at most 1e15 cycles (or inf, "
                 "the asymptotic state)", v);
        return usage(cmd, what);
      }
      o->has_N = 1;
    } else if (option_value(argc, argv, &i, "--points", &o->points)) {
      if (o->points == NULL) return usage(cmd, "--points needs a file");
    } else if (option_value(argc, argv, &i, "--out", &o->out)) {
      if (o->out == NULL) return usage(cmd, "--out needs a file");
    } else if (option_value(argc, argv, &i, "--instants", &v)) {
      char *end;
      if (v == NULL) return usage(cmd, "--instants needs a number");
      o->instants = strtol(v, &end, 10);
      if (end == v || *end != '\0' || o->instants < 2 ||
          o->instants > 100000) {
        char what[CLI_ERR_LEN];
        snprintf(what, sizeof what, "--instants %.40s: a whole number from 2 "
                 "to 100000", v);
        return usage(cmd, what);
      }
    } else if (strcmp(argv[i], "--progress") == 0) {
      o->progress = 1;
    } else if (strcmp(argv[i], "--strict") == 0) {
      o->strict = 1;
    } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
      static const char *const OPTIONS[] = {"--N", "--points", "--out",
                                            "--instants", "--progress",
                                            "--strict", "--help", NULL};
      option_unknown(stderr, cmd, argv[i], OPTIONS);
      return usage_line(cmd);
    } else if (o->path != NULL) {
      return usage(cmd, "one case file only");
    } else {
      o->path = argv[i];
    }
  }
  if (o->path == NULL) return usage(cmd, "a case file is needed");
  if (!o->has_N) return usage(cmd, "--N is needed");
  if (o->points == NULL) return usage(cmd, "--points is needed");
  if (o->out == NULL) return usage(cmd, "--out is needed");
  return 0;
}

/* ------------------------------------------------------------ the case */

typedef struct {
  case_file cf;
  fatigue_section fs;
  fw_case *c;
  double *x, *z;
  size_t n;
  out_file out; /* --out, open from before the run */
  double Qstar; /* Q* in the case's force unit (dimensionless: P-bar -
                   Q-bar, the tangential load 2 Q / (pi mu R E*)) */
} cycle_run;

static void cycle_run_free(cycle_run *r) {
  out_abort(&r->out);
  fw_case_destroy(r->c);
  case_file_free(&r->cf);
  free(r->x);
  free(r->z);
  memset(r, 0, sizeof *r);
}

/* The distances from c* to the SINGULAR_ELEMENTS-th node below it
 * (*in) and above it (*out): the band the mesh does not resolve; 0 if
 * the nodes cannot be had or there are too few. */
static void singular_band(fw_case *c, double c_star, double *in,
                          double *out) {
  size_t n = 0, i, below = 0;
  double *nodes;
  *in = *out = 0.0;
  if (fw_get_nodes(c, 0, NULL, &n) != FW_OK || n < 2 ||
      (nodes = malloc(n * sizeof *nodes)) == NULL)
    return;
  if (fw_get_nodes(c, n, nodes, &n) == FW_OK) {
    while (below < n && nodes[below] < c_star)
      below++; /* nodes[below] is the first node at or above c* */
    i = below + SINGULAR_ELEMENTS - (below < n && nodes[below] > c_star);
    if (below >= SINGULAR_ELEMENTS && i < n) {
      *in = c_star - nodes[below - SINGULAR_ELEMENTS];
      *out = nodes[i] - c_star;
    }
  }
  free(nodes);
}

/* A third body of finite shear modulus (gamma > 0, kt finite; kt_bar >
 * 0): the load cycle is then not computed at finite N. */
static int third_body_yields(const case_file *cf) {
  int si = cf->units == FW_UNITS_SI;
  double kt = NAN, gamma = NAN;
  fw_params_get(cf->prm, si ? FW_KT : FW_KT_BAR, &kt);
  fw_params_get(cf->prm, FW_GAMMA, &gamma);
  return gamma > 0 && (si ? isfinite(kt) && kt > 0 : kt > 0);
}

static void third_body_refusal(const case_file *cf, char *msg, size_t cap);

/* Read everything and run the case to N; 0, or the exit status. */
static int prepare(const cycle_options *o, cycle_run *r) {
  char err[4 * CLI_ERR_LEN] = ""; /* room for every missing key, a table's hints */
  int st;
  memset(r, 0, sizeof *r);
  if (case_file_read(o->path, &r->cf, err, sizeof err) != 0 ||
      read_fatigue(o->path, &r->cf, &r->fs, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s\n", o->path, err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  if (read_points(o->points, r->cf.units == FW_UNITS_SI, &r->x, &r->z, &r->n,
                  err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s\n", err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  case_file_notes(&r->cf, stderr);
  int warned = plausibility_warn_inputs(o->path, &r->cf, stderr);
  if (o->strict && warned > 0) {
    plausibility_refusal(warned, 0, err, sizeof err);
    fprintf(stderr, "fretwear: %s: %s\n", o->path, err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  clash_outputs outs = {NULL, NULL, NULL, o->out};
  if (output_clash(&r->cf, o->path, o->points, &outs, err, sizeof err) != 0 ||
      output_foreign("--out", o->out, FOREIGN_CYCLE, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s: %s (nothing was run)\n", o->path, err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  if (out_open(&r->out, o->out, err, sizeof err) != 0) {
    fprintf(stderr, "fretwear: %s (nothing was run)\n", err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  interrupt_who(o->path);
  if (run_choose_nodes(&r->cf, isfinite(o->N) ? o->N : 0, err, sizeof err)) {
    fprintf(stderr, "fretwear: %s: %s\n", o->path, err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  if ((st = fw_case_create(r->cf.prm, &r->c)) != FW_OK) {
    char msg[2 * CLI_ERR_LEN];
    snprintf(msg, sizeof msg, "%s", fw_params_errmsg(r->cf.prm));
    plausibility_derived_refusal(&r->cf, msg, sizeof msg);
    case_file_locate(&r->cf, msg, sizeof msg);
    plausibility_mesh_hint(&r->cf, msg, sizeof msg);
    table_hint(&r->cf, NAN, msg, sizeof msg);
    fprintf(stderr, "fretwear: %s: %s\n", o->path, msg);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  if (third_body_yields(&r->cf) && isfinite(o->N)) {
    /* refused as the library would after the run to N, before it */
    char msg[2 * CLI_ERR_LEN];
    third_body_refusal(&r->cf, msg, sizeof msg);
    fprintf(stderr, "fretwear: %s: %s\n", o->path, msg);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  double a0 = NAN, c_star = NAN, band_in, band_out;
  if (fw_get_scalar(r->c, FW_SCALAR_A0, &a0) == FW_OK &&
      fw_get_scalar(r->c, FW_SCALAR_C_STAR, &c_star) == FW_OK) {
    /* before any wear the stresses at c* are bounded (Mindlin's): no
     * band to warn of */
    if (o->N > 0)
      singular_band(r->c, c_star, &band_in, &band_out);
    else
      band_in = band_out = 0.0;
    warned = plausibility_warn_contact(o->path, &r->cf, a0, c_star, stderr) +
             plausibility_warn_fatigue(o->path, &r->cf, r->fs.L, a0, c_star,
                                       band_in, band_out, o->points, r->n,
                                       r->x, r->z, stderr);
  }
  if (o->strict && warned > 0) {
    plausibility_refusal(warned, 0, err, sizeof err);
    fprintf(stderr, "fretwear: %s: %s\n", o->path, err);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  run_options ro = {NULL, o->progress ? 2 : isatty(2), NULL, NULL};
  if (o->N > 0 && run_advance(r->c, &r->cf, &ro, o->N, err, sizeof err)) {
    char msg[2 * CLI_ERR_LEN];
    snprintf(msg, sizeof msg, "%s", err);
    table_hint(&r->cf, a0 - c_star, msg, sizeof msg);
    fprintf(stderr, "fretwear: %s: %s\n", o->path, msg);
    cycle_run_free(r);
    return EXIT_REFUSED;
  }
  double P = 0, Q = 0;
  if (r->cf.units == FW_UNITS_SI) {
    fw_params_get(r->cf.prm, FW_Q_STAR, &r->Qstar);
  } else {
    fw_params_get(r->cf.prm, FW_P_BAR, &P);
    fw_params_get(r->cf.prm, FW_Q_BAR, &Q);
    r->Qstar = P - Q;
  }
  return 0;
}

/* v at full precision (as the other CSVs; -0 as 0). */
static void put_number(FILE *fp, double v) {
  char buf[32];
  number_format(buf, sizeof buf, v + 0.0);
  fputs(buf, fp);
}

/* Complete the output file; 0, or EXIT_REFUSED (printed). */
static int commit(out_file *o) {
  char err[CLI_ERR_LEN] = "";
  if (out_commit(o, err, sizeof err) == 0) return 0;
  fprintf(stderr, "fretwear: %s\n", err);
  return EXIT_REFUSED;
}

/* Q / Q* of instant j of M on a branch (fretwear.h). */
static double load_ratio(int branch, long j, long M) {
  double r = j + 1 == M ? -1.0 : 1.0 - 2.0 * (double)j / (double)(M - 1);
  return branch == FW_BRANCH_UNLOAD ? r : -r;
}

/* A third body of finite shear modulus: the library cannot follow the
 * load cycle (its message speaks of the superposition). Said for the
 * user: what kt is, in the case's keys and units, and what to give. */
static void third_body_refusal(const case_file *cf, char *msg, size_t cap) {
  int si = cf->units == FW_UNITS_SI;
  double kt = NAN, gamma = NAN;
  fw_params_get(cf->prm, si ? FW_KT : FW_KT_BAR, &kt);
  fw_params_get(cf->prm, FW_GAMMA, &gamma);
  snprintf(msg, cap,
           "line %d: %s = %g%s with gamma = %g (line %d): stress and fatigue "
           "cannot be computed with a third body that yields in shear. %s "
           "is the debris layer's %s, and under the shear q the layer "
           "(gamma w thick) shears, which moves the stick-slip boundary "
           "during the load cycle in a way the load-cycle solution does not "
           "follow. Give instead %s",
           case_file_key_line(cf, "case", si ? "kt" : "kt_bar"),
           si ? "kt" : "kt_bar", kt, si ? " Pa" : "", gamma,
           case_file_key_line(cf, "case", "gamma"), si ? "kt" : "kt_bar",
           si ? "shear modulus (Pa)" : "shear compliance, pi E*/(2 k_t)",
           si ? "gamma = 0, or, for a layer rigid in "
                "shear, the case in dimensionless keys with kt_bar = 0 (an "
                "SI case cannot say rigid: kt must be a number > 0 Pa; "
                "fretwear run CASE.ini --json - prints the case's P_bar, "
                "Q_bar, Kw_bar, d_bar and kappa_bar under \"derived\")"
              : "kt_bar = 0 (a layer rigid in shear) or gamma = 0");
  size_t n = strlen(msg);
  snprintf(msg + n, cap - n, ". --N inf is computed with the third body as "
           "given: at N = inf the slip zones carry no pressure and the stick "
           "zone has no wear, so the layer is nowhere loaded and the state "
           "does not depend on gamma, %s or %s", si ? "kappa" : "kappa_bar",
           si ? "kt" : "kt_bar");
}

/* The library refused the fatigue or stress request: its message, at the
 * line of the key it is about ([fatigue] nu, ...); first > 0: it was
 * about the block of points from index first (0-based) of --points. */
static void cycle_refused(const cycle_options *o, const cycle_run *r,
                          size_t first) {
  char msg[2 * CLI_ERR_LEN];
  snprintf(msg, sizeof msg, "%s", fw_case_errmsg(r->c));
  if (strstr(msg, "breaks the superposition") != NULL) {
    third_body_refusal(&r->cf, msg, sizeof msg);
  } else {
    if (first > 0) {
      size_t n = strlen(msg);
      snprintf(msg + n, sizeof msg - n, " (the point numbers counted from "
               "point %zu of --points, the first of its block)", first);
    }
    case_file_locate(&r->cf, msg, sizeof msg);
  }
  fprintf(stderr, "fretwear: %s: %s\n", o->path, msg);
}

int cmd_stress(int argc, char **argv) {
  cycle_options o;
  cycle_run r;
  int rc = parse_options(argc, argv, 1, &o);
  if (rc != 0) return rc < 0 ? 0 : rc;
  if ((rc = prepare(&o, &r)) != 0) return rc;
  size_t M = (size_t)o.instants;
  double *out = malloc(8 * M * r.n * sizeof *out);
  if (out == NULL) {
    fprintf(stderr, "fretwear: out of memory (%zu points)\n", r.n);
    cycle_run_free(&r);
    return EXIT_REFUSED;
  }
  int st = fw_cycle_get_stress_history(r.c, M, r.fs.nu, r.n, r.x, r.z, out);
  FILE *fp = r.out.fp;
  if (st != FW_OK) {
    cycle_refused(&o, &r, 0);
    rc = EXIT_REFUSED;
  } else {
    static const char *const names[2] = {"unload", "reload"};
    fprintf(fp, "x,z,branch,Q,sxx,szz,sxz,syy\n");
    for (int b = 0; b < 2; b++)
      for (size_t j = 0; j < M; j++)
        for (size_t i = 0; i < r.n; i++) {
          const double *s = out + ((i * 2 + (size_t)b) * M + j) * 4;
          put_number(fp, r.x[i]);
          fputc(',', fp);
          put_number(fp, r.z[i]);
          fprintf(fp, ",%s", names[b]);
          double row[5] = {load_ratio(b, (long)j, (long)M) * r.Qstar, s[0],
                           s[1], s[2], s[3]};
          for (int q = 0; q < 5; q++) {
            fputc(',', fp);
            put_number(fp, row[q]);
          }
          fputc('\n', fp);
        }
    rc = commit(&r.out);
    if (rc == 0 && strcmp(o.out, "-") != 0)
      fprintf(stderr, "fretwear: %s: written: %s (%zu rows: %zu point%s x "
              "2 branches x %zu instant%s)\n", o.path, o.out, r.n * 2 * M,
              r.n, r.n == 1 ? "" : "s", M, M == 1 ? "" : "s");
  }
  free(out);
  cycle_run_free(&r);
  return rc;
}

/* The criteria whose constants [fatigue] gives (SWT needs none; k_fs
 * comes with sigma_y, fatigue_section.h): their FW_FATIGUE_* bits. A
 * sigma_y below SIGMA_Y_MPA_HINT Pa in an SI case looks like MPa: a
 * warning (with strict a refusal: 0, printed). */
#define SIGMA_Y_MPA_HINT 1e5
static unsigned fatigue_criteria(const char *path, const case_file *cf,
                                 const fatigue_section *fs, int strict) {
  unsigned which = FW_FATIGUE_SWT;
  char msg[2 * CLI_ERR_LEN];
  if (!isnan(fs->k_findley)) which |= FW_FATIGUE_FINDLEY;
  if (!isnan(fs->k_fs)) which |= FW_FATIGUE_FATEMI_SOCIE;
  if (cf->units == FW_UNITS_SI && !isnan(fs->sigma_y) &&
      fs->sigma_y < SIGMA_Y_MPA_HINT) {
    snprintf(msg, sizeof msg, "[fatigue] sigma_y = %g Pa is below %g Pa: in "
             "an SI case sigma_y is in Pa (800 MPa is sigma_y = 8e8)",
             fs->sigma_y, SIGMA_Y_MPA_HINT);
    case_file_locate(cf, msg, sizeof msg);
    fprintf(stderr, "fretwear: %s: warning: %s\n", path, msg);
    if (strict) {
      plausibility_refusal(1, 1, msg, sizeof msg);
      fprintf(stderr, "fretwear: %s: %s\n", path, msg);
      return 0;
    }
  }
  return which;
}

/* With Q* = 0 the load does not cycle: SWT and Fatemi-Socie, products of
 * a strain range, are 0 on every plane, and have no critical plane (their
 * angle cells are empty); Findley's k sigma_n,max has one. */
static int no_critical_plane(const cycle_run *r, unsigned bit) {
  return r->Qstar == 0 && bit != FW_FATIGUE_FINDLEY;
}

/* Value v of criterion bit in a fatigue CSV cell: empty if not computed. */
static void cell(FILE *fp, unsigned which, unsigned bit, double v) {
  fputc(',', fp);
  if (which & bit) put_number(fp, v);
}

/* A critical plane's angle within this many degrees below 180 is written
 * as 0, the same plane, so that one plane has one angle. The search
 * refines to 1e-6 degree, but where the parameter hardly changes with the
 * angle the plane found near 0 lies up to some 3e-3 degree below 180
 * (179.99718 for Fatemi-Socie at x = -1.25 mm, z = 0.01 mm in the test
 * case fatigue_wrap.ini). */
#define ANGLE_WRAP_DEG 1e-2

/* theta in [0, 180): theta and theta - 180 are one plane. */
static double plane_angle(double theta) {
  theta = fmod(theta, 180.0);
  if (theta < 0) theta += 180.0;
  return theta > 180.0 - ANGLE_WRAP_DEG ? 0.0 : theta;
}

/* Points per library call: an interrupt is looked at between blocks. */
#define POINT_BLOCK 128

/* The fatigue parameters of r's points into out and, with [fatigue] L,
 * their critical-distance averages into cd (6 values a point each), block
 * by block; the number of points done: r->n, or fewer on an interrupt
 * (interrupt_caught) or a refusal of the library about the block from
 * there. */
static size_t fatigue_points(const cycle_run *r, const fw_fatigue_constants *k,
                             size_t M, double *out, double *cd) {
  size_t i, m;
  for (i = 0; i < r->n; i += m) {
    m = r->n - i < POINT_BLOCK ? r->n - i : POINT_BLOCK;
    if (interrupt_caught() ||
        fw_fatigue_parameters(r->c, k, M, m, r->x + i, r->z + i,
                              out + 6 * i) != FW_OK ||
        (!isnan(r->fs.L) &&
         fw_fatigue_critical_distance(r->c, k, M, r->fs.L, 90.0, m, r->x + i,
                                      r->z + i, cd + 6 * i) != FW_OK))
      return i;
  }
  return r->n;
}

int cmd_fatigue(int argc, char **argv) {
  cycle_options o;
  cycle_run r;
  int rc = parse_options(argc, argv, 0, &o);
  if (rc != 0) return rc < 0 ? 0 : rc;
  if ((rc = prepare(&o, &r)) != 0) return rc;
  unsigned which = fatigue_criteria(o.path, &r.cf, &r.fs, o.strict);
  if (which == 0) {
    cycle_run_free(&r);
    return EXIT_REFUSED;
  }
  size_t M = (size_t)o.instants, ns = 0;
  double *out = malloc(6 * r.n * sizeof *out);
  double *xs = malloc(r.n * sizeof *xs), *ruiz = malloc(r.n * sizeof *ruiz);
  double *cd = malloc(6 * r.n * sizeof *cd);
  int has_L = !isnan(r.fs.L);
  if (out == NULL || xs == NULL || ruiz == NULL || cd == NULL) {
    fprintf(stderr, "fretwear: out of memory (%zu points)\n", r.n);
    rc = EXIT_REFUSED;
  }
  fw_fatigue_constants k = {which, r.fs.nu, r.fs.k_findley, r.fs.k_fs,
                            r.fs.sigma_y};
  for (size_t i = 0; rc == 0 && i < r.n; i++)
    if (r.z[i] == 0) xs[ns++] = r.x[i]; /* Ruiz: surface points */
  size_t done = 0;
  if (rc == 0 && (done = fatigue_points(&r, &k, M, out, cd)) < r.n) {
    if (interrupt_caught())
      fprintf(stderr, "fretwear: %s: interrupted by %s after %zu of %zu "
              "points; written: nothing; not written: %s\n", o.path,
              interrupt_name(), done, r.n, o.out);
    else
      cycle_refused(&o, &r, done);
    rc = EXIT_REFUSED;
  }
  if (rc == 0 && fw_fatigue_ruiz(r.c, M, ns, xs, ruiz) != FW_OK) {
    cycle_refused(&o, &r, 0);
    rc = EXIT_REFUSED;
  }
  FILE *fp = r.out.fp;
  if (rc == 0) {
    fprintf(fp, "x,z,swt,swt_angle_deg,findley,findley_angle_deg,"
                "fatemi_socie,fatemi_socie_angle_deg,ruiz%s\n",
            has_L ? ",swt_point,findley_point,fatemi_socie_point,swt_line,"
                    "findley_line,fatemi_socie_line"
                  : "");
    static const unsigned bits[3] = {FW_FATIGUE_SWT, FW_FATIGUE_FINDLEY,
                                     FW_FATIGUE_FATEMI_SOCIE};
    for (size_t i = 0, is = 0; i < r.n; i++) {
      const double *v = out + 6 * i;
      put_number(fp, r.x[i]);
      fputc(',', fp);
      put_number(fp, r.z[i]);
      for (int q = 0; q < 6; q++) /* values and angles in turn */
        if (q % 2 && no_critical_plane(&r, bits[q / 2]))
          fputc(',', fp);
        else
          cell(fp, which, bits[q / 2], q % 2 ? plane_angle(v[q]) : v[q]);
      fputc(',', fp);
      if (r.z[i] == 0) /* Ruiz's F2 is a surface quantity */
        put_number(fp, ruiz[is++]);
      for (int q = 0; has_L && q < 6; q++)
        cell(fp, which, bits[q % 3], cd[6 * i + q]);
      fprintf(fp, "\n");
    }
    rc = commit(&r.out);
    if (rc == 0 && strcmp(o.out, "-") != 0)
      fprintf(stderr, "fretwear: %s: written: %s (%zu row%s, one a point)\n",
              o.path, o.out, r.n, r.n == 1 ? "" : "s");
  }
  free(out);
  free(xs);
  free(ruiz);
  free(cd);
  cycle_run_free(&r);
  return rc;
}
