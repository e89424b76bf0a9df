/*
 * Unit slips in SI case files (plausibility.h). The ranges, in SI units:
 * radii of contact pads and cylinders from 0.1 mm to 10 m, flat
 * half-widths up to 0.1 m and 10 R, contact half-widths a(0) up to 0.1 m,
 * Q_star / (mu P) at least 0.01 (below it, a thin slip zone: a Q* in N/mm
 * given with P in N/m), Young's moduli from 1e8 Pa (soft polymers) to
 * 1.2e12 Pa (diamond), wear coefficients Kw from 1e-20 to 1e-10 1/Pa
 * (Kw = 2 k: specific wear rates k of metals, ceramics and polymers, 1e-9
 * to 1e-1 mm^3/(N m), are Kw = 2e-18 to 2e-10), and a contact that reaches
 * over its rounded edge no more than 0.3 R (a slope of 0.3 there; the
 * half-space theory needs small slopes), a contact at least 100 um wide
 * whose mean pressure P/(2 a(0)) is from 1e-5 E to E/20. In both unit
 * systems: a smoothing cutoff at most 3 times the slip zone's width
 * a(0) - c* (the filter's error is 1.7 % of W at 1.7 times, 26 % at 5.5
 * times), a critical distance L at most 5 a(0), fatigue points not all
 * farther than 10 a(0) from the contact, no point of a table file off
 * the median of the points around it by more than half the table's rise
 * (table_spike.h).
 */
#include "plausibility.h"
#include "table_length.h"

#include <math.h>
#include <string.h>

#include "keys.h"
#include "smooth_advice.h"
#include "table_hint.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define R_MIN 1e-4
#define R_MAX 1.0 /* a railway wheel is 0.46 m; a pad of 5 mm in mm is 5 */
#define D_MAX 0.1
#define D_OVER_R 10.0
#define A0_MAX 0.1
#define Q_OVER_MU_P_MIN 0.01
#define MU_MAX 2.0 /* friction coefficients of metals: 0.1 to 1.5 */
#define LIGHT_OVER_E 1e-5
#define E_MIN 1e8
#define E_MAX 1.2e12
#define KW_MIN 1e-20
#define KW_MAX 1e-10
#define EDGE_REACH 0.3
#define A0_MIN 100e-6 /* fretting tests: a(0) of 0.1 to 2 mm */
#define PRESSURE_OVER_E 20.0
/* The points near +-c* named in its warning, at most. */
#define SINGULAR_SHOWN 5
#define L_OVER_A0 5.0
#define POINTS_OVER_A0 10.0
/* Below this many nodes W(N) is more than about 3 % off (W(1e6) against
 * nodes = 400: 8 and 11 % off at 20 and 30 nodes, 3 to 5 % at 50, 1 to 2 %
 * at 80, 0.4 to 1 % at 120, on si_steel.ini and on a Hertz cylinder). */
#define COARSE_NODES 50

/* The value of [case] key name as read, or NAN. */
static double input(const case_file *cf, const char *name, int *line) {
  for (size_t i = 0; i < cf->n_inputs; i++)
    if (strcmp(cf->inputs[i].name, name) == 0) {
      *line = cf->inputs[i].line;
      return cf->inputs[i].value;
    }
  return NAN;
}

/* The warnings written since the last public function began. */
static int n_warned;

static void warn(FILE *fp, const char *path, int line, const char *what) {
  n_warned++;
  if (line > 0)
    fprintf(fp, "fretwear: %s: warning: line %d: %s\n", path, line, what);
  else
    fprintf(fp, "fretwear: %s: warning: %s\n", path, what);
}

/* A length key (R, d) above hi m: it looks like mm. */
static void warn_mm(FILE *fp, const char *path, const case_file *cf,
                    const char *name, double hi, const char *what_has) {
  char what[CLI_ERR_LEN];
  int line = 0;
  double v = input(cf, name, &line);
  if (!(v > hi))
    return;
  snprintf(what, sizeof what, "%s = %g m is above %g m, more than %s; if %s "
           "is in mm, it is %s = %g (m)", name, v, hi, what_has, name, name,
           v * 1e-3);
  warn(fp, path, line, what);
}

/* A flat half-width d above 0.1 m or 10 R (flat_rounded SI cases): a d
 * in mm given as m. 1 and the words in text (line: d's line) if so. */
static int d_fix(const case_file *cf, char *text, size_t cap, int *line) {
  int r_line = 0;
  double d = input(cf, "d", line), R = input(cf, "R", &r_line);
  if (cf->units != FW_UNITS_SI || cf->profile_table ||
      !(d > D_MAX || d > D_OVER_R * R))
    return 0;
  snprintf(text, cap, "d = %g m is above %s, more than any contact pad's "
           "flat half-width (the contact would be %.2g m wide); if d is in "
           "mm, it is d = %g (m)", d, d > D_MAX ? "0.1 m" : "10 R", 2.0 * d,
           d * 1e-3);
  return 1;
}

/* kappa, kt (kappa_bar, kt_bar) given with gamma = 0: ignored. */
static void warn_third_body(const char *path, const case_file *cf, FILE *fp) {
  int si = cf->units == FW_UNITS_SI, line = 0, l_kappa = 0, l_kt = 0;
  const char *kappa = si ? "kappa" : "kappa_bar", *kt = si ? "kt" : "kt_bar";
  char what[CLI_ERR_LEN];
  if (input(cf, "gamma", &line) != 0.0)
    return;
  int has_kappa = !isnan(input(cf, kappa, &l_kappa));
  int has_kt = !isnan(input(cf, kt, &l_kt));
  if (!has_kappa && !has_kt)
    return;
  snprintf(what, sizeof what, "%s%s%s %s given with gamma = 0 (line %d): "
           "ignored, the third body's moduli act only with gamma > 0 (the "
           "share of the wear kept in the contact)",
           has_kappa ? kappa : "", has_kappa && has_kt ? " and " : "",
           has_kt ? kt : "", has_kappa && has_kt ? "are" : "is", line);
  warn(fp, path, has_kappa ? l_kappa : l_kt, what);
}

/* A mesh coarse enough for a mesh error of several % while the err
 * columns show only the stepping's (no mesh_error, no nodes = auto). */
static void warn_coarse_mesh(const char *path, const case_file *cf,
                             FILE *fp) {
  char what[CLI_ERR_LEN];
  double n = 0;
  if (cf->nodes_auto || cf->mesh_error ||
      fw_params_get(cf->prm, FW_NODES, &n) != FW_OK || !(n < COARSE_NODES))
    return;
  snprintf(what, sizeof what, "nodes = %.0f is a coarse mesh: W(N) may be "
           "several %% off (against nodes = 400: 8 to 11 %% at 20 to 30 "
           "nodes, 3 to 5 %% at 50, 1 to 2 %% at 80), and the err columns "
           "hold the stepping's error only: add mesh_error = yes to [solver] "
           "to see the mesh's, or choose nodes = auto (or 200, the default)",
           n);
  warn(fp, path, case_file_key_line(cf, "solver", "nodes"), what);
}

/* A point of the table file far off the others (table_spike.h; both
 * unit systems). */
static void warn_spike(const char *path, const case_file *cf, FILE *fp) {
  const case_table *t = &cf->table;
  char what[2 * CLI_ERR_LEN];
  if (!cf->profile_table || t->spike.line == 0)
    return;
  table_spike_words(&t->spike, t->file, cf->units == FW_UNITS_SI,
                    t->x_scale, t->f_scale, what, sizeof what);
  warn(fp, path, case_file_key_line(cf, "profile", "table"), what);
}

/* mu above MU_MAX, likely a percentage: said in text, with its line. */
static int mu_percent(const case_file *cf, char *text, size_t cap,
                      int *line) {
  double mu = input(cf, "mu", line);
  if (!(mu > MU_MAX))
    return 0;
  snprintf(text, cap, "mu = %g is above %g, more than the friction "
           "coefficient of any metal pair (0.1 to 1.5): if it is a "
           "percentage, write mu = %g", mu, MU_MAX, mu / 100.0);
  return 1;
}

/* An E below E_MIN Pa read in each unit that makes it a modulus of
 * E_MIN to E_MAX Pa, as numbers in Pa: "210 GPa is E = 2.1e+11, 210 MPa
 * is E = 2.1e+08" (units, "GPa or MPa", to unit); "" if none does. */
static void e_fix(double E, char *text, size_t cap, char *unit,
                  size_t unit_cap) {
  static const struct {
    const char *name;
    double scale;
  } READ[] = {{"GPa", 1e9}, {"MPa", 1e6}, {"kPa", 1e3}};
  size_t k = 0, u = 0;
  text[0] = '\0';
  if (unit_cap > 0)
    unit[0] = '\0';
  for (size_t i = 0; i < sizeof READ / sizeof READ[0]; i++) {
    double pa = E * READ[i].scale;
    if (!(E > 0 && pa >= E_MIN && pa <= E_MAX) || k >= cap || u >= unit_cap)
      continue;
    k += (size_t)snprintf(text + k, cap - k, "%s%g %s is E = %g",
                          k > 0 ? ", " : "", E, READ[i].name, pa);
    u += (size_t)snprintf(unit + u, unit_cap - u, "%s%s", u > 0 ? " or " : "",
                          READ[i].name);
  }
}

/* Kw above KW_MAX read as a specific wear rate k in mm^3/(N m): "if 3e-05
 * is k in mm^3/(N m), it is Kw = 6e-14"; 0 if that is no wear coefficient
 * either. */
static int kw_fix(double Kw, char *text, size_t cap) {
  if (!(Kw > KW_MAX && 2e-9 * Kw <= KW_MAX))
    return 0;
  snprintf(text, cap, "if %g is k in mm^3/(N m), it is Kw = %g", Kw,
           2e-9 * Kw);
  return 1;
}

int plausibility_warn_inputs(const char *path, const case_file *cf,
                              FILE *fp) {
  n_warned = 0;
  char what[CLI_ERR_LEN];
  int line = 0;
  double v;
  warn_third_body(path, cf, fp);
  warn_coarse_mesh(path, cf, fp);
  warn_spike(path, cf, fp);
  if (mu_percent(cf, what, sizeof what, &line))
    warn(fp, path, line, what);
  if (cf->units != FW_UNITS_SI)
    return n_warned;
  if (!cf->profile_table) {
    v = input(cf, "R", &line);
    if (v < R_MIN) {
      snprintf(what, sizeof what, "R = %g m is below 0.1 mm, the smallest "
               "radius of a contact pad (R is in m: 5 mm is R = 0.005)", v);
      warn(fp, path, line, what);
    }
    warn_mm(fp, path, cf, "R", R_MAX, "a fretting contact's radius");
    if (d_fix(cf, what, sizeof what, &line))
      warn(fp, path, line, what);
  }
  int q_line = 0, mu_line = 0, p_line = 0;
  double Q = input(cf, "Q_star", &q_line), mu = input(cf, "mu", &mu_line),
         P = input(cf, "P", &p_line);
  if (Q > 0 && mu > 0 && mu <= MU_MAX && P > 0 &&
      Q / (mu * P) < Q_OVER_MU_P_MIN) {
    snprintf(what, sizeof what, "Q*/(mu P) = %.2g is tiny: a thin slip zone "
             "that hardly wears; if Q_star is in N/mm, it is Q_star = %g "
             "(N per metre of contact length, like P = %g N/m)",
             Q / (mu * P), Q * 1e3, P);
    warn(fp, path, q_line, what);
  }
  v = input(cf, "E", &line);
  if (v < E_MIN || v > E_MAX) {
    char fix[160] = "", unit[32];
    if (v < E_MIN)
      e_fix(v, fix, sizeof fix, unit, sizeof unit);
    snprintf(what, sizeof what, "E = %g Pa is %s (E is in Pa, 1e8 to "
             "1.2e12 Pa from soft polymers to diamond%s%s)", v,
             v < E_MIN ? "below 1e8 Pa, the modulus of soft polymers"
                       : "above 1.2e12 Pa, the modulus of diamond",
             fix[0] != '\0' ? ": " : "", fix);
    warn(fp, path, line, what);
  }
  v = input(cf, "Kw", &line);
  if (v > 0 && (v < KW_MIN || v > KW_MAX)) {
    size_t n = (size_t)snprintf(what, sizeof what, "Kw = %g 1/Pa is %s the "
             "wear coefficients of metals, ceramics and polymers (1e-20 to "
             "1e-10 1/Pa); Kw = 2 k, k the specific wear rate in m^3/(N m) "
             "= 1/Pa, and k in mm^3/(N m) is Kw = 2e-9 k", v,
             v > KW_MAX ? "above" : "below");
    char fix[96];
    if (kw_fix(v, fix, sizeof fix) && n < sizeof what)
      snprintf(what + n, sizeof what - n, ": %s", fix);
    warn(fp, path, line, what);
  }
  if (table_unit_fix(cf, 1, what, sizeof what)) {
    char text[2 * CLI_ERR_LEN];
    snprintf(text, sizeof text, "[profile] the table spans x = 0 to %g m "
             "and f = 0 to %g m above its centre: %s", cf->table.x_max,
             cf->table.f_rise, what);
    warn(fp, path, case_file_key_line(cf, "profile", "table"), text);
  }
  return n_warned;
}

/* The fixes of a load given in other units, after what[0..k): in N/mm,
 * or a force in N on a pad of length t. */
static void load_fixes(char *what, size_t cap, size_t k, const case_file *cf,
                       double P) {
  int q_line = 0;
  double Q = input(cf, "Q_star", &q_line);
  if (k < cap)
    k += (size_t)snprintf(what + k, cap - k, "if they are in N/mm, multiply "
                          "them by 1000: P = %g", P * 1e3);
  if (Q > 0 && k < cap)
    k += (size_t)snprintf(what + k, cap - k, ", Q_star = %g (line %d)",
                          Q * 1e3, q_line);
  if (k < cap)
    snprintf(what + k, cap - k, "; if they are forces in N on a pad of "
             "length t along the contact, divide them by t in m (P = %g N "
             "on t = 0.01 m is P = %g N/m)", P, P / 0.01);
}

/* The contact that P makes, in SI cases: wider than 0.1 m, narrower than
 * 100 um, or a mean pressure above E/20 (no elastic contact carries that)
 * or below 1e-5 E (a light load): P's unit. */
static void warn_load(const char *path, const case_file *cf, double a0,
                      FILE *fp) {
  char what[CLI_ERR_LEN];
  int line = 0, e_line = 0;
  double E = input(cf, "E", &e_line), P = input(cf, "P", &line);
  char a0_text[96]; /* a table case's a(0) also in the unit of its x */
  if (cf->units != FW_UNITS_SI || isnan(P))
    return;
  table_length(1, a0, cf->profile_table ? cf->table.x_scale : 1.0, 6,
               a0_text, sizeof a0_text);
  if (a0 > A0_MAX) {
    int d_line = 0;
    double d = cf->profile_table ? 0.0 : input(cf, "d", &d_line);
    if (d_fix(cf, what, sizeof what, &d_line))
      return; /* warned of before the run */
    char d_mm[96] = "";
    if (d > 0)
      snprintf(d_mm, sizeof d_mm, " and d (m; if d = %g is in mm, it is "
               "d = %g)", d, d * 1e-3);
    snprintf(what, sizeof what, "the contact half-width a(0) = %s is "
             "above 0.1 m, wider than any contact pad: check the units of "
             "%s%s and of P (N per metre of contact length, P = %g N/m)",
             a0_text, cf->profile_table ? "the table (x_unit and f_unit in "
             "[profile]: m unless given)" : "R (m)", d_mm, P);
    warn(fp, path, line, what);
  } else if (a0 < A0_MIN) {
    size_t k = (size_t)snprintf(what, sizeof what, "the contact half-width "
             "a(0) = %g m (%.3g um) is below 100 um, narrower than fretting "
             "tests make (0.1 to 2 mm): P and Q_star are in N per metre of "
             "contact length; ", a0, a0 * 1e6);
    load_fixes(what, sizeof what, k, cf, P);
    warn(fp, path, line, what);
  } else if (P / (2.0 * a0) > E / PRESSURE_OVER_E) {
    snprintf(what, sizeof what, "the mean contact pressure P/(2 a(0)) = %g "
             "Pa is above E/20 = %g Pa, more than an elastic contact "
             "carries: check the unit of P (N per metre of contact length, "
             "P = %g N/m) and of E (Pa, line %d)", P / (2.0 * a0),
             E / PRESSURE_OVER_E, P, e_line);
    warn(fp, path, line, what);
  } else if (P / (2.0 * a0) < LIGHT_OVER_E * E) {
    size_t k = (size_t)snprintf(what, sizeof what, "the mean contact "
             "pressure P/(2 a(0)) = %.3g Pa (a(0) = %s) is below 1e-5 E = "
             "%.3g Pa, a light load for its contact: P and Q_star are in N "
             "per metre of contact length (P = %g N/m); ", P / (2.0 * a0),
             a0_text,
             LIGHT_OVER_E * E, P);
    load_fixes(what, sizeof what, k, cf, P);
    warn(fp, path, line, what);
  }
}

/* A smoothing cutoff of a measured trace much wider than the slip zone:
 * the filter changes the contact. */
static void warn_smooth(const char *path, const case_file *cf, double a0,
                        double c_star, FILE *fp) {
  char what[2 * CLI_ERR_LEN];
  const case_table *t = &cf->table;
  int si = cf->units == FW_UNITS_SI;
  double cutoff = t->smooth * (si ? t->x_scale : 1.0), slip = a0 - c_star;
  if (!cf->profile_table || !(t->smooth > 0) || !(cutoff > SMOOTH_SLIP * slip))
    return;
  /* slip in the unit of smooth (x_unit; R) */
  double width = si ? slip / t->x_scale : slip;
  const char *unit = !si ? "R" : t->x_scale == 1e-3 ? "mm"
                     : t->x_scale == 1e-6 ? "um" : "m";
  char in_m[48] = "", fix[CLI_ERR_LEN], blank_unit[8];
  if (si && t->x_scale != 1.0)
    snprintf(in_m, sizeof in_m, " = %.3g m", slip);
  snprintf(blank_unit, sizeof blank_unit, " %s", unit);
  if (!smooth_impossible(t->spacing, width, blank_unit, fix, sizeof fix))
    snprintf(fix, sizeof fix, "give a shorter cutoff, at most smooth = %.2g "
             "(%g times the slip zone's width) and as short as the noise of "
             "the trace allows", SMOOTH_SLIP * width, SMOOTH_SLIP);
  snprintf(what, sizeof what, "[profile] smooth = %g %s is %.2g times the "
           "slip zone's width a(0) - c* = %.3g %s%s: a cutoff that wide "
           "changes the contact (on si_steel.ini's pad, 5.5 times it made "
           "W(1e6) 26 %% too large, 1.7 times 1.7 %%); %s", t->smooth, unit,
           cutoff / slip, width, unit, in_m, fix);
  warn(fp, path, case_file_key_line(cf, "profile", "smooth"), what);
}

int plausibility_warn_contact(const char *path, const case_file *cf,
                               double a0, double c_star, FILE *fp) {
  n_warned = 0;
  char what[CLI_ERR_LEN];
  int line = 0;
  double R, d;
  warn_load(path, cf, a0, fp);
  warn_smooth(path, cf, a0, c_star, fp);
  if (cf->units != FW_UNITS_SI || cf->profile_table)
    return n_warned;
  d = input(cf, "d", &line);
  R = input(cf, "R", &line);
  if (!(a0 - d > EDGE_REACH * R))
    return n_warned;
  snprintf(what, sizeof what, "the contact reaches a(0) - d = %g m over "
           "the rounded edge, more than 0.3 R = %g m: slopes of the edge "
           "above 0.3 are beyond the half-space theory of the model; check "
           "the units of R (m), P (N per metre of contact length) and E "
           "(Pa)", a0 - d, EDGE_REACH * R);
  warn(fp, path, line, what);
  return n_warned;
}

/* The points of points within the band (band_in inside, band_out
 * outside) of (+-c*, 0), named (at most SINGULAR_SHOWN of them) in one
 * warning. */
static void warn_singular(const char *path, const case_file *cf,
                          double c_star, double band_in, double band_out,
                          const char *points, size_t n, const double *x,
                          const double *z, FILE *fp) {
  char what[2 * CLI_ERR_LEN], list[CLI_ERR_LEN / 2] = "";
  const char *unit = cf->units == FW_UNITS_SI ? " m" : " R";
  size_t near = 0, used = 0, i;
  if (!(band_in > 0) || !(band_out > 0) || !(c_star > 0))
    return;
  for (i = 0; i < n; i++) {
    double dx = fabs(x[i]) - c_star;
    if (!(hypot(dx, z[i]) <= (dx < 0 ? band_in : band_out)))
      continue;
    if (++near <= SINGULAR_SHOWN && used < sizeof list)
      used += (size_t)snprintf(list + used, sizeof list - used,
                               "%spoint %zu (x = %.6g%s, z = %.3g%s)",
                               near == 1 ? "" : ", ", i + 1, x[i], unit,
                               z[i], unit);
  }
  if (near == 0)
    return;
  snprintf(what, sizeof what, "%s: %s%s %s within %d mesh elements of the "
           "stick-slip boundary x = +-c* = +-%.6g%s at the surface (%.3g%s "
           "inside it, %.3g%s outside), where the stresses are singular and "
           "the mesh does not resolve them: the values there change with "
           "the mesh (more nodes) and are no limit; read them farther from "
           "c*, or use the point and line methods ([fatigue] L)", points,
           list, near > SINGULAR_SHOWN ? ", ..." : "",
           near == 1 ? "is" : near > SINGULAR_SHOWN ? "and more are" : "are",
           SINGULAR_ELEMENTS, c_star, unit, band_in, unit, band_out, unit);
  warn(fp, path, 0, what);
}

int plausibility_warn_fatigue(const char *path, const case_file *cf,
                               double L, double a0, double c_star,
                               double band_in, double band_out,
                               const char *points,
                               size_t n, const double *x, const double *z,
                               FILE *fp) {
  n_warned = 0;
  char what[CLI_ERR_LEN];
  int si = cf->units == FW_UNITS_SI;
  const char *unit = si ? " m" : " R";
  double nearest = HUGE_VAL;
  if (L > L_OVER_A0 * a0) {
    size_t k = (size_t)snprintf(what, sizeof what, "[fatigue] L = %g%s is "
             "%.3g times the contact half-width a(0) = %.3g%s: a critical "
             "distance is a fraction of the contact", L, unit, L / a0, a0,
             unit);
    if (si && L * 1e-3 <= L_OVER_A0 * a0 && k < sizeof what)
      snprintf(what + k, sizeof what - k, "; if L is in mm, it is L = %g "
               "(m)", L * 1e-3);
    warn(fp, path, case_file_key_line(cf, "fatigue", "L"), what);
  }
  for (size_t i = 0; i < n; i++) {
    double dx = fmax(fabs(x[i]) - a0, 0.0);
    nearest = fmin(nearest, hypot(dx, z[i]));
  }
  if (n > 0 && nearest > POINTS_OVER_A0 * a0) {
    snprintf(what, sizeof what, "%s: every point is farther than %g a(0) "
             "from the contact (the nearest %.3g%s, a(0) = %.3g%s): points "
             "far from the contact: check their unit (x and z in%s, the "
             "case's length unit)", points, POINTS_OVER_A0, nearest, unit,
             a0, unit, si ? " m" : " R");
    warn(fp, path, 0, what);
  }
  warn_singular(path, cf, c_star, band_in, band_out, points, n, x, z, fp);
  return n_warned;
}

/* The wider of the flat's half-width d and the Hertz contact's of R
 * (a^2 = 4 P R / (pi E*)), E* = E / (2 (1 - nu^2)). */
static double contact_width(const case_file *cf, double P, double R) {
  int line = 0;
  double E = input(cf, "E", &line), nu = input(cf, "nu", &line);
  double d = input(cf, "d", &line), Es = E / (2.0 * (1.0 - nu * nu));
  double a = sqrt(4.0 * P * R / (M_PI * Es));
  return d > a ? d : a;
}

/* The mean pressure P over that contact. */
static double light_pressure(const case_file *cf, double P, double R) {
  return P / (2.0 * contact_width(cf, P, R));
}

/* A flat_rounded contact whose mean pressure is below 1e-5 E (2 MPa on
 * steel): a P in N/mm given as N/m is likelier than a narrow contact. */
static int light_contact(const case_file *cf, double P, double R) {
  int line = 0;
  return !cf->profile_table &&
         light_pressure(cf, P, R) < LIGHT_OVER_E * input(cf, "E", &line);
}

/* text before msg, if it fits. */
static void prepend(char *msg, size_t cap, const char *text) {
  size_t lm = strlen(msg), lt = strlen(text);
  if (lm + lt + 1 > cap)
    return;
  memmove(msg + lt, msg, lm + 1);
  memcpy(msg, text, lt);
}

/* The likelier unit slip put before msg (mesh: a refusal of the mesh,
 * else of the stepping). */
static void unit_hint(const case_file *cf, char *msg, size_t cap, int mesh) {
  int line = 0, q_line = 0, mu_line = 0;
  double P, Q, mu, R;
  size_t k;
  char fix[CLI_ERR_LEN], text[2 * CLI_ERR_LEN];
  /* the likelier cause first, before the advice of the refusal */
  if (d_fix(cf, fix, sizeof fix, &line)) { /* its words: warned before */
    snprintf(text, sizeof text, "line %d: d looks like mm given as m (the "
             "warning above), which would explain this: ", line);
    prepend(msg, cap, text);
    return;
  }
  R = input(cf, "R", &line);
  if (R < R_MIN || R > R_MAX || table_unit_fix(cf, 0, fix, sizeof fix))
    return; /* R or the table's unit is the likelier slip, named */
  P = input(cf, "P", &line);
  Q = input(cf, "Q_star", &q_line);
  mu = input(cf, "mu", &mu_line);
  if (isnan(P))
    return;
  if (mu_percent(cf, fix, sizeof fix, &mu_line)) {
    snprintf(text, sizeof text, "line %d: %s, which would explain this: ",
             mu_line, fix);
    prepend(msg, cap, text);
    return;
  }
  if (Q > 0 && mu > 0 && Q / (mu * P) < Q_OVER_MU_P_MIN) {
    snprintf(text, sizeof text, "Q*/(mu P) = %.2g is tiny, a thin slip "
             "zone: check the unit of Q_star (line %d), N per metre of "
             "contact length like P: Q_star = %g N/m (%g N/mm would be "
             "Q_star = %g), which would explain this: ", Q / (mu * P),
             q_line, Q, Q, Q * 1e3);
    prepend(msg, cap, text);
    return;
  }
  if (!light_contact(cf, P, R)) {
    if (!mesh)
      return;
    k = strlen(msg);
    if (k + 1 < cap && contact_width(cf, P, R) < A0_MIN)
      snprintf(msg + k, cap - k, "; the contact is very narrow for its "
               "mesh: if it should not be, check the unit of P (line %d), N "
               "per metre of contact length: P = %g N/m (%g N/mm would be "
               "P = %g)", line, P, P, P * 1e3);
    return;
  }
  snprintf(text, sizeof text, "P = %g N/m (line %d) is a light load for "
           "its contact (a mean pressure of about %.2g Pa): check the unit "
           "of P, N per metre of contact length (%g N/mm would be P = %g)",
           P, line, light_pressure(cf, P, R), P, P * 1e3);
  if (Q > 0) {
    k = strlen(text);
    snprintf(text + k, sizeof text - k, ", and of Q_star (line %d): "
             "%g N/mm would be Q_star = %g", q_line, Q, Q * 1e3);
  }
  k = strlen(text);
  snprintf(text + k, sizeof text - k, ", which would explain this: ");
  prepend(msg, cap, text);
}

void plausibility_mesh_hint(const case_file *cf, char *msg, size_t cap) {
  if (cf->units == FW_UNITS_SI && (strstr(msg, "raise nodes") != NULL ||
                                   strstr(msg, "no mesh up to nodes") != NULL))
    unit_hint(cf, msg, cap, 1);
}

void plausibility_stepping_hint(const case_file *cf, char *msg, size_t cap) {
  if (cf->units == FW_UNITS_SI &&
      strncmp(msg, "the stepping could not go on", 28) == 0)
    unit_hint(cf, msg, cap, 0);
}

void plausibility_refusal(int n, int ran, char *err, size_t errlen) {
  snprintf(err, errlen, "--strict: the %s above %s a refusal: fix the value "
           "%s, or run without --strict to accept %s (nothing was %s)",
           n == 1 ? "warning" : "warnings", n == 1 ? "is" : "are each",
           n == 1 ? "it names" : "each names", n == 1 ? "it" : "them",
           ran ? "written" : "run");
}

/* The SI keys each derived dimensionless value of the library is made of,
 * with its formula. */
static const struct {
  const char *derived, *formula, *keys[4];
} DERIVED[] = {
    {"P_bar", "2 P / (pi R E*)", {"P", "R", "E", NULL}},
    {"Kw_bar", "pi mu E* Kw / 2", {"Kw", "mu", "E", NULL}},
    {"d_bar", "d / R", {"d", "R", NULL, NULL}},
    {"kappa_bar", "pi E* / (2 kappa)", {"kappa", "E", NULL, NULL}},
    {"kt_bar", "pi E* / (2 kt)", {"kt", "E", NULL, NULL}},
};

/* The fix of an SI key whose value is implausible for its unit (E or Kw,
 * as the warnings say), to text; its line to *line; 0 if none is. */
static int culprit(const case_file *cf, const char *const *keys, char *text,
                   size_t cap, int *line) {
  for (size_t i = 0; i < 4 && keys[i] != NULL; i++) {
    double v = input(cf, keys[i], line);
    char fix[160] = "", unit[32];
    if (strcmp(keys[i], "E") == 0 && v < E_MIN) {
      e_fix(v, fix, sizeof fix, unit, sizeof unit);
      if (fix[0] == '\0')
        continue;
      snprintf(text, cap, "E = %g Pa looks like %s (the warning above): E "
               "is in Pa: %s", v, unit, fix);
      return 1;
    }
    if (strcmp(keys[i], "Kw") == 0 && kw_fix(v, fix, sizeof fix)) {
      snprintf(text, cap, "Kw = %g 1/Pa looks like a specific wear rate k "
               "in mm^3/(N m) (the warning above): Kw = 2 k with k in "
               "m^3/(N m) = 1/Pa; %s", v, fix);
      return 1;
    }
  }
  return 0;
}

void plausibility_derived_refusal(const case_file *cf, char *msg,
                                  size_t cap) {
  char name[32], bounds[96], values[CLI_ERR_LEN] = "", fix[CLI_ERR_LEN];
  const char *at = strstr(msg, "the SI values give ");
  double v;
  size_t k, n = 0;
  int line = 0, fix_line = 0;
  if (cf->units != FW_UNITS_SI || at == NULL ||
      sscanf(at, "the SI values give %31[A-Za-z_] = %lg, and %*[A-Za-z_] "
             "must be %95[^(]", name, &v, bounds) != 3)
    return;
  for (k = 0; k < sizeof DERIVED / sizeof DERIVED[0]; k++)
    if (strcmp(DERIVED[k].derived, name) == 0)
      break;
  if (k == sizeof DERIVED / sizeof DERIVED[0])
    return;
  n = strlen(bounds);
  while (n > 0 && bounds[n - 1] == ' ')
    bounds[--n] = '\0';
  n = 0;
  for (size_t i = 0; i < 4 && DERIVED[k].keys[i] != NULL && n < sizeof values;
       i++) {
    const char *key = DERIVED[k].keys[i];
    const char *unit = key_unit(key, KEY_SI);
    double x = input(cf, key, &line);
    n += (size_t)snprintf(values + n, sizeof values - n, "%s%s = %g%s%s "
                          "(line %d)", i == 0 ? "" : ", ", key, x,
                          strcmp(unit, "-") == 0 ? "" : " ",
                          strcmp(unit, "-") == 0 ? "" : unit, line);
  }
  if (culprit(cf, DERIVED[k].keys, fix, sizeof fix, &fix_line))
    snprintf(msg, cap, "line %d: %s. The values %s give %s = %s = %.6g, and "
             "it must be %s", fix_line, fix, values, name, DERIVED[k].formula,
             v, bounds);
  else
    snprintf(msg, cap, "the values %s give %s = %s = %.6g (E* = E / (2 (1 - "
             "nu^2))), and it must be %s: check their units", values, name,
             DERIVED[k].formula, v, bounds);
}
