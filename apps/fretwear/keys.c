/*
 * The key reference of case files (keys.h). The bounds printed here are the
 * library's (fw_param_bounds), said in words.
 */
#include "keys.h"

#include <string.h>
#include <strings.h>

static const key_doc KEYS[] = {
    {"case", "units", KEY_BOTH, "", "dimensionless",
     "dimensionless (the paper's scaling) or si (not case-sensitive)"},
    {"case", "profile", KEY_BOTH, "", "flat_rounded",
     "flat_rounded (flat part d with edges of radius R; d = 0: Hertz "
     "cylinder) or table (the points of [profile])"},
    {"case", "E", KEY_SI, "Pa", "", "Young's modulus of both bodies, > 0"},
    {"case", "nu", KEY_SI, "-", "", "Poisson's ratio, > -1 and < 0.5"},
    {"case", "R", KEY_SI, "m", "", "radius of the rounded edges, > 0"},
    {"case", "d", KEY_SI, "m", "",
     "half-width of the flat part, >= 0 (0: Hertz cylinder of radius R)"},
    {"case", "P", KEY_SI, "N/m", "", "normal load per metre of contact "
     "length, > 0"},
    {"case", "Q_star", KEY_SI, "N/m", "", "amplitude of the tangential "
     "load per metre of contact length, >= 0 and < mu P"},
    {"case", "mu", KEY_BOTH, "-", "", "friction coefficient, > 0 and <= 1000 (SI: "
     "required; dimensionless: only for sigma_xx)"},
    {"case", "Kw", KEY_SI, "1/Pa", "", "wear coefficient of dw/dN = "
     "2 Kw |s| p, >= 0: a measured Archard coefficient k is Kw = 2 k (k "
     "in m^3/(N m) = 1/Pa) or Kw = 2e-9 k (k in mm^3/(N m)); the k of the "
     "pair (the volume both bodies lose), as w counts both"},
    {"case", "gamma", KEY_BOTH, "-", "", "share of the worn material kept "
     "in the contact as a third body, >= 0 and < 1 (0: all removed)"},
    {"case", "kappa", KEY_SI, "Pa", "", "modulus of the third body in "
     "compression: the layer (thickness gamma w) is compressed by "
     "gamma w p / kappa, > 0; only if gamma > 0"},
    {"case", "kt", KEY_SI, "Pa", "", "modulus of the third body in shear: "
     "the layer shears by gamma w q / kt along x, > 0; only if gamma > 0"},
    {"case", "P_bar", KEY_DIMLESS, "-", "", "normal load 2P/(pi R E*), > 0 "
     "and <= 1; E* = E/(2(1 - nu^2))"},
    {"case", "Q_bar", KEY_DIMLESS, "-", "", "stick-zone load "
     "2(mu P - Q*)/(pi mu R E*), > 0 and <= P_bar"},
    {"case", "Kw_bar", KEY_DIMLESS, "-", "", "wear coefficient "
     "pi mu E* Kw / 2, >= 0 and <= 1e6"},
    {"case", "d_bar", KEY_DIMLESS, "-", "", "flat half-width d/R, >= 0 and <= 1e6"},
    {"case", "kappa_bar", KEY_DIMLESS, "-", "", "third-body compression "
     "compliance pi E*/(2 kappa), >= 0 and <= 1e12 (0: rigid); only if "
     "gamma > 0"},
    {"case", "kt_bar", KEY_DIMLESS, "-", "", "third-body shear compliance "
     "pi E*/(2 kt), >= 0 and <= 1e12 (0: rigid in shear); only if gamma "
     "> 0"},
    {"solver", "report", KEY_BOTH, "cycles", "",
     "the N to report, ascending whole numbers, comma-separated, continued "
     "on indented lines; logspace(FROM, TO, COUNT); then optionally steady "
     "(the end of the running-in) and inf (the asymptotic state)"},
    {"solver", "nodes", KEY_BOTH, "-", "200", "mesh elements n, a whole "
     "number from 16 to 4000, or auto: the least n found whose mesh-error "
     "estimates of a(N) and W(N) at the last report N meet mesh_tol"},
    {"solver", "mesh_tol", KEY_BOTH, "-", "1e-3", "nodes = auto: the "
     "relative mesh error of a(N) and W(N) to meet, > 0 and < 1"},
    {"solver", "stepping", KEY_BOTH, "", "adaptive",
     "adaptive (blocks under error control) or growing (dN = dN_ratio N)"},
    {"solver", "rtol", KEY_BOTH, "-", "1e-4", "relative tolerance of a "
     "block's local error, >= 1e-12 and <= 0.5"},
    {"solver", "atol", KEY_BOTH, "m", "0", "absolute tolerance on the wear "
     "depth w (dimensionless cases: w/R), >= 0"},
    {"solver", "mesh_error", KEY_BOTH, "", "no", "yes: also estimate the "
     "mesh error at every report (a companion run on 2n elements: about "
     "8x the run time)"},
    {"solver", "dN_ratio", KEY_BOTH, "-", "0.02", "growing: dN = max(1, "
     "dN_ratio N), > 0"},
    {"solver", "dN_max", KEY_BOTH, "cycles", "none", "growing: largest "
     "block, > 0"},
    {"solver", "scheme", KEY_BOTH, "", "bdf2", "time scheme of the "
     "blocks: bdf2 (L-stable) or trapezoid (the paper's rule, rings for "
     "long blocks; the default of the C, C++ and Fortran library, which "
     "thus differs from the CLI's)"},
    {"profile", "table", KEY_BOTH, "", "", "a text file of points, one a "
     "line, columns separated by commas, tabs or blanks (relative to the "
     "case file)"},
    {"profile", "columns", KEY_BOTH, "", "1, 2", "the columns of x and f "
     "in the file, counted from 1"},
    {"profile", "x_unit", KEY_SI, "", "m", "unit of x in the table: m, mm "
     "or um (also \xC2\xB5m)"},
    {"profile", "f_unit", KEY_SI, "", "m", "unit of f in the table: m, mm "
     "or um (also \xC2\xB5m)"},
    {"profile", "symmetrize", KEY_BOTH, "", "no", "yes: the table is a "
     "trace across the whole pad (x increasing, any origin); it is folded "
     "about the middle of its x range and f is the mean of the two halves "
     "(linear interpolation)"},
    {"profile", "smooth", KEY_BOTH, "unit of x", "none", "the cutoff "
     "wavelength of a Gaussian filter of the trace (ISO 16610-21: half the "
     "amplitude passes at the cutoff), for noisy measured traces, e.g. 10 "
     "to 30 times the spacing of the points and at most 3 times the slip "
     "zone's width a(0) - c*, in the unit of x (x_unit; dimensionless: "
     "R)"},
    {"profile", "monotone", KEY_BOTH, "", "no", "yes: f is replaced by its "
     "least-squares non-decreasing fit from the centre outwards (isotonic "
     "regression: each decreasing run of points gets the mean of its f), "
     "after symmetrize; with smooth, the fit is filtered and fitted "
     "again"},
    {"profile", "x", KEY_BOTH, "m", "", "or the points inline: x, "
     "comma-separated (dimensionless: x/R)"},
    {"profile", "f", KEY_BOTH, "m", "", "and f, the height above the "
     "centre (dimensionless: f/R)"},
    {"fatigue", "nu", KEY_DIMLESS, "-", "", "Poisson's ratio for stress "
     "and fatigue, > -1 and < 0.5 (SI cases use [case] nu)"},
    {"fatigue", "k_findley", KEY_BOTH, "-", "none", "Findley's constant "
     "(fatigue: without it the Findley cells are empty)"},
    {"fatigue", "k_fs", KEY_BOTH, "-", "none", "Fatemi-Socie's constant, "
     "given with sigma_y (without both the Fatemi-Socie cells are empty)"},
    {"fatigue", "sigma_y", KEY_BOTH, "Pa", "none", "yield stress for "
     "Fatemi-Socie, > 0 (dimensionless cases: in pi E*/2)"},
    {"fatigue", "L", KEY_BOTH, "m", "none", "critical distance of the point "
     "and line methods, > 0 (dimensionless cases: in R)"},
};
#define N_KEYS (sizeof KEYS / sizeof KEYS[0])

/* A value of each required key, as in the case files of fretwear init
 * (and the third body's of tests/cli/small_si_third_body.ini). */
static const struct {
  const char *name;
  int systems;
  const char *value;
} EXAMPLES[] = {
    {"E", KEY_SI, "210e9"},         {"nu", KEY_SI, "0.3"},
    {"R", KEY_SI, "0.05"},          {"d", KEY_SI, "0.002"},
    {"P", KEY_SI, "6e5"},           {"Q_star", KEY_SI, "1.8e5"},
    {"mu", KEY_BOTH, "0.5"},        {"Kw", KEY_SI, "5.5e-13"},
    {"gamma", KEY_BOTH, "0"},       {"kappa", KEY_SI, "1.65e11"},
    {"kt", KEY_SI, "3.18e11"},      {"P_bar", KEY_DIMLESS, "0.631e-5"},
    {"Q_bar", KEY_DIMLESS, "0.310e-5"}, {"Kw_bar", KEY_DIMLESS, "0.0495"},
    {"d_bar", KEY_DIMLESS, "0.002"}, {"kappa_bar", KEY_DIMLESS, "1.1"},
    {"kt_bar", KEY_DIMLESS, "0.57"},
};

const char *key_example(const char *name, int system) {
  size_t i;
  for (i = 0; i < sizeof EXAMPLES / sizeof EXAMPLES[0]; i++)
    if ((EXAMPLES[i].systems & system) && strcmp(EXAMPLES[i].name, name) == 0)
      return EXAMPLES[i].value;
  return NULL;
}

const key_doc *key_find(const char *section, const char *name) {
  size_t i;
  for (i = 0; i < N_KEYS; i++)
    if (strcmp(KEYS[i].section, section) == 0 &&
        strcmp(KEYS[i].name, name) == 0)
      return &KEYS[i];
  return NULL;
}

size_t key_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b), i, j, row[64];
  if (la >= 64 || lb >= 64)
    return (size_t)-1;
  for (j = 0; j <= lb; j++)
    row[j] = j;
  for (i = 1; i <= la; i++) {
    size_t diag = row[0];
    row[0] = i;
    for (j = 1; j <= lb; j++) {
      size_t up = row[j], best = diag + (a[i - 1] != b[j - 1]);
      if (up + 1 < best)
        best = up + 1;
      if (row[j - 1] + 1 < best)
        best = row[j - 1] + 1;
      diag = up;
      row[j] = best;
    }
  }
  return row[lb];
}

const char *key_nearest(const char *section, const char *name,
                        int *case_only) {
  const char *best = NULL;
  size_t i, d_best = 3; /* at most 2 edits, and fewer than the key has */
  *case_only = 0;
  for (i = 0; i < N_KEYS; i++) {
    if (strcmp(KEYS[i].section, section) != 0)
      continue;
    if (strcasecmp(KEYS[i].name, name) == 0) {
      *case_only = 1;
      return KEYS[i].name;
    }
    size_t d = key_distance(KEYS[i].name, name);
    if (d < d_best && d < strlen(KEYS[i].name)) {
      d_best = d;
      best = KEYS[i].name;
    }
  }
  return best;
}

const char *key_unit(const char *name, int system) {
  size_t i;
  for (i = 0; i < N_KEYS; i++)
    if ((strcmp(KEYS[i].section, "case") == 0 ||
         strcmp(KEYS[i].section, "solver") == 0) &&
        strcmp(KEYS[i].name, name) == 0 && (KEYS[i].systems & system))
      return system == KEY_DIMLESS && strcmp(KEYS[i].unit, "m") == 0
                 ? "-"
                 : KEYS[i].unit;
  return "";
}

void keys_print_help(FILE *fp) {
  const char *section = "";
  size_t i;
  for (i = 0; i < N_KEYS; i++) {
    const key_doc *k = &KEYS[i];
    if (strcmp(section, k->section) != 0) {
      section = k->section;
      fprintf(fp, "\n[%s]\n", section);
    }
    fprintf(fp, "  %-10s %-6s %s", k->name,
            k->systems == KEY_SI ? "SI" : k->systems == KEY_DIMLESS ? "dim." : "",
            k->meaning);
    if (k->unit[0] != '\0' && strcmp(k->unit, "-") != 0)
      fprintf(fp, " [%s]", k->unit);
    if (k->dflt[0] != '\0')
      fprintf(fp, " (default %s)", k->dflt);
    fputc('\n', fp);
  }
}
