/*
 * Plots of the CSV outputs through gnuplot (plot.h). Each file is told by
 * its header line (the history CSV's or the profile CSV's); gnuplot writes
 * each PNG to a temporary name, renamed once gnuplot has finished well.
 */
#include "plot.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/wait.h>
#include <unistd.h>

#include "byte_order_mark.h"
#include "fretwear.h"
#include "output.h"
#include "output_foreign.h"
#include "sort_doubles.h"
#include "summary.h"

#define PROFILE_HEADER "x,p,q,s,w,sigma_xx,p_err,w_err"

enum { FILE_HISTORY, FILE_PROFILE };

/* Which output a CSV file is, by its first line; -1 with err if neither. */
static int file_kind(const char *path, char *err, size_t errlen) {
  char line[512];
  FILE *fp = fopen(path, "r");
  int kind = -1;
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  if (utf16_byte_order_mark(fp)) {
    fclose(fp);
    snprintf(err, errlen, "%s: " UTF16_TEXT, path);
    return -1;
  }
  skip_byte_order_mark(fp); /* a CSV saved again by a spreadsheet */
  line[0] = '\0';
  if (fgets(line, sizeof line, fp) != NULL) {
    line[strcspn(line, "\r\n")] = '\0';
    if (strcmp(line, HISTORY_HEADER) == 0)
      kind = FILE_HISTORY;
    else if (strcmp(line, PROFILE_HEADER) == 0)
      kind = FILE_PROFILE;
  }
  fclose(fp);
  if (kind < 0 && strncmp(line, "x,z,swt,", 8) == 0)
    snprintf(err, errlen, "%s: a CSV of fretwear fatigue, which fretwear "
             "plot does not draw (it draws the history CSV of --history and "
             "the profile CSVs of --csv-dir): map it with the gnuplot script "
             "examples/swt_map.gp (in share/fretwear/examples once "
             "installed): gnuplot -e \"file='%s'\" examples/swt_map.gp",
             path, path);
  else if (kind < 0)
    snprintf(err, errlen, "%s: not a fretwear history CSV (--history) or "
             "profile CSV (--csv-dir)", path);
  return kind;
}

/* Share of the pressures (and of the shear tractions) below the top of
 * the pressure (and shear) axis. */
#define P_QUANTILE 0.99
/* The top of those axes over that quantile. */
#define P_HEADROOM 1.2

/* The axis labels' units: [0] SI, [1] dimensionless, [2] not known; and
 * the factors from the CSV's units to the axes' (SI: x and a in mm, p and
 * q in MPa, s and w in um, W in um^2 = um^3 per um of contact length;
 * dimensionless: the scaling (6.1) of the profile CSV). */
typedef struct {
  const char *x, *p, *q, *s, *w, *a, *W;
  double sx, sp, sq, ss, sw, sa, sW;
} axis_units;

static const axis_units UNITS[3] = {
    {"mm", "MPa", "MPa", "um", "um", "mm", "um^2", 1e3, 1e-6, 1e-6, 1e6,
     1e6, 1e3, 1e12},
    {"x/R", "p/(pi E*/2)", "q/(pi mu E*/2)", "s/(mu R)", "w/R", "a/R",
     "W/R^2", 1, 1, 1, 1, 1, 1, 1},
    {"case units", "case units", "case units", "case units", "case units",
     "case units", "case units", 1, 1, 1, 1, 1, 1, 1},
};

static const axis_units *units_of(int units) {
  return units == FW_UNITS_SI ? &UNITS[0]
         : units == FW_UNITS_DIMENSIONLESS ? &UNITS[1]
                                           : &UNITS[2];
}

/* The quantile q of the values > 0 of column col (from 1: 2 is p, 3 is
 * q) of the profile files; 0 if there are none, NAN if out of memory. */
static double column_quantile(const char *const *files, const int *kind,
                              size_t n, int col, double q) {
  double *p = NULL, v, res;
  size_t np = 0, cap = 0, i;
  for (i = 0; i < n; i++) {
    char line[1024];
    FILE *fp = kind[i] == FILE_PROFILE ? fopen(files[i], "r") : NULL;
    if (fp == NULL)
      continue;
    while (fgets(line, sizeof line, fp) != NULL) {
      const char *cell = line;
      int k;
      for (k = 1; k < col && cell != NULL; k++)
        if ((cell = strchr(cell, ',')) != NULL)
          cell++;
      if (cell == NULL || sscanf(cell, "%lf", &v) != 1 || !(v > 0))
        continue;
      if (np == cap) {
        double *np_ = realloc(p, (cap = cap ? 2 * cap : 1024) * sizeof *p);
        if (np_ == NULL) {
          free(p);
          fclose(fp);
          return NAN;
        }
        p = np_;
      }
      p[np++] = v;
    }
    fclose(fp);
  }
  if (np == 0) {
    free(p);
    return 0.0;
  }
  sort_doubles(p, np);
  res = p[(size_t)(q * (double)(np - 1))];
  free(p);
  return res;
}

/* The smallest and largest x (column 1) of the profile files. */
static void x_range(const char *const *files, const int *kind, size_t n,
                    double *lo, double *hi) {
  *lo = HUGE_VAL;
  *hi = -HUGE_VAL;
  for (size_t i = 0; i < n; i++) {
    char line[1024];
    double x;
    FILE *fp = kind[i] == FILE_PROFILE ? fopen(files[i], "r") : NULL;
    while (fp != NULL && fgets(line, sizeof line, fp) != NULL)
      if (sscanf(line, "%lf", &x) == 1 && isfinite(x)) {
        *lo = fmin(*lo, x);
        *hi = fmax(*hi, x);
      }
    if (fp != NULL)
      fclose(fp);
  }
}

/* The largest |x| with p > 0 (column 2) of the profile files: a(N) of the
 * widest contact; 0 if none. */
static double contact_reach(const char *const *files, const int *kind,
                            size_t n) {
  double reach = 0.0;
  for (size_t i = 0; i < n; i++) {
    char line[1024];
    double x, p;
    FILE *fp = kind[i] == FILE_PROFILE ? fopen(files[i], "r") : NULL;
    while (fp != NULL && fgets(line, sizeof line, fp) != NULL)
      if (sscanf(line, "%lf,%lf", &x, &p) == 2 && p > 0 && isfinite(x))
        reach = fmax(reach, fabs(x));
    if (fp != NULL)
      fclose(fp);
  }
  return reach;
}

/* The default x range of the profile plot over the contact: this many
 * times its widest half-width. */
#define X_OVER_A 1.2

/* Most intervals between the labels of the x axis of a profile panel:
 * each label ("-0.0025") then has room, unrotated. */
#define X_TIC_INTERVALS 4

/* A tic step of 1, 2 or 5 times a power of 10 that cuts span into at most
 * X_TIC_INTERVALS intervals; 0 if span is not positive. */
static double x_tic_step(double lo, double hi) {
  static const double MULT[] = {1.0, 2.0, 5.0, 10.0};
  double span = hi - lo, base;
  if (!(span > 0) || !isfinite(span))
    return 0.0;
  base = pow(10.0, floor(log10(span / X_TIC_INTERVALS)));
  for (size_t k = 0; k < sizeof MULT / sizeof *MULT; k++) {
    /* the intervals between the labels that fall inside [lo, hi] (a
     * range of +-0.41 has 4 at a step of 0.2, where span / step is 4.1) */
    double step = MULT[k] * base;
    double gaps = floor(hi / step + 1e-9) - ceil(lo / step - 1e-9);
    if (gaps <= X_TIC_INTERVALS)
      return step;
  }
  return 10.0 * base;
}

/* A path as a gnuplot string literal (single quotes doubled). */
static void quoted(FILE *gp, const char *s) {
  fputc('\'', gp);
  for (; *s != '\0'; s++) {
    if (*s == '\'')
      fputc('\'', gp);
    fputc(*s, gp);
  }
  fputc('\'', gp);
}

/* Most intervals between the labelled tics of the N axis: each label
 * ("1e12") then has room. */
#define N_TIC_INTERVALS 6

/* The decades lo, hi (10^lo <= N <= 10^hi) of the cycle counts N > 0 of a
 * history CSV (N = 0 and inf left out); 0, 1 if there are none. */
static void cycle_decades(const char *file, int *lo, int *hi) {
  char line[1024];
  double nmin = HUGE_VAL, nmax = 0.0, N;
  FILE *fp = fopen(file, "r");
  while (fp != NULL && fgets(line, sizeof line, fp) != NULL)
    if (sscanf(line, "%lf", &N) == 1 && N > 0 && isfinite(N)) {
      nmin = fmin(nmin, N);
      nmax = fmax(nmax, N);
    }
  if (fp != NULL)
    fclose(fp);
  *lo = nmax > 0 ? (int)floor(log10(nmin) + 1e-9) : 0;
  *hi = nmax > 0 ? (int)ceil(log10(nmax) - 1e-9) : 1;
  if (*hi <= *lo)
    *hi = *lo + 1;
}

/* The reference values of a history CSV: a(0) (its row of state start)
 * and, with a row of state inf, a_inf and (1-gamma)W_inf; NAN if absent. */
static void history_references(const char *file, double *a0, double *a_inf,
                               double *W_inf) {
  char line[1024];
  FILE *fp = fopen(file, "r");
  *a0 = *a_inf = *W_inf = NAN;
  while (fp != NULL && fgets(line, sizeof line, fp) != NULL) {
    const char *state = strrchr(line, ',');
    double a, W;
    char N[32];
    if (state == NULL ||
        sscanf(line, "%31[^,],%lf,%*[^,],%lf", N, &a, &W) != 3)
      continue;
    if (strncmp(state + 1, "start", 5) == 0)
      *a0 = a;
    else if (strncmp(state + 1, "inf", 3) == 0) {
      *a_inf = a;
      *W_inf = W;
    }
  }
  if (fp != NULL)
    fclose(fp);
}

/* The significant digits that tell the labels of an axis over [lo, hi]
 * apart: those of hi's size over the range's, and 2 more for the tic step
 * (a from 0.00125 to 0.00126: 0.001250, 0.001252, ...: 5 or more). */
static int axis_digits(double lo, double hi) {
  double span = hi - lo, big = fmax(fabs(lo), fabs(hi));
  int d;
  if (!(span > 0) || !(big > 0))
    return 6;
  d = (int)ceil(log10(big / span)) + 2;
  return d < 3 ? 3 : d > 15 ? 15 : d;
}

/* The smallest and largest finite a (column 2) of a history CSV. */
static void a_range(const char *file, double *lo, double *hi) {
  char line[1024];
  FILE *fp = fopen(file, "r");
  double a;
  *lo = HUGE_VAL;
  *hi = -HUGE_VAL;
  while (fp != NULL && fgets(line, sizeof line, fp) != NULL)
    if (sscanf(line, "%*[^,],%lf", &a) == 1 && isfinite(a)) {
      *lo = fmin(*lo, a);
      *hi = fmax(*hi, a);
    }
  if (fp != NULL)
    fclose(fp);
}

/* A dashed horizontal line at v (nothing if v is NAN), a function of the
 * plot command, so that the y range holds it... */
static void reference(FILE *gp, double v) {
  if (isnan(v))
    return;
  fprintf(gp, ", %.17g with lines dt 2 lc rgb 'gray40' notitle", v);
}

/* ...and its name inside the frame, the lower line's above it, the upper
 * line's below it: at the right end (right) for the line the curve starts
 * on (a(0): its first point would sit on a label at the left), at the
 * left end for the line it reaches (a_inf, W_inf: at the right the curve
 * would sit on it); the y range has room above and below. */
static void reference_label(FILE *gp, double v, const char *name,
                            int upper, int right) {
  if (isnan(v))
    return;
  fprintf(gp, "set label '%s' at graph %s, first %.17g %s offset 0,%s "
          "front\n", name, right ? "0.97" : "0.03", v,
          right ? "right" : "left", upper ? "-0.8" : "0.8");
}

/* The name of a file without its directory and .csv, quoted for gnuplot
 * after "fretwear <version>: ", and then note (if not ""). */
static void title_of(FILE *gp, const char *name, size_t len,
                     const char *note) {
  char text[800];
  snprintf(text, sizeof text, "fretwear %s: %.*s%s", fw_version_string(),
           (int)len, name, note);
  quoted(gp, text);
}

/* A history CSV of a run that failed or was interrupted ends with "# the
 * run was interrupted after N = 100: ..." (or "failed"): " (partial: the
 * run was interrupted after N = 100)" to note, else "". */
static void history_partial(const char *file, char *note, size_t cap) {
  char line[1024];
  FILE *fp = fopen(file, "r");
  note[0] = '\0';
  while (fp != NULL && fgets(line, sizeof line, fp) != NULL)
    if (strncmp(line, "# the run ", 10) == 0)
      snprintf(note, cap, " (partial: %.*s)", (int)strcspn(line + 2, ":\n"),
               line + 2);
  if (fp != NULL)
    fclose(fp);
}

static const char *base_name(const char *path);

static void history_script(FILE *gp, const char *png, const char *file,
                           const axis_units *u) {
  int lo, hi, step;
  double a0, a_inf, W_inf, a_lo, a_hi;
  char partial[256];
  const char *base = base_name(file);
  size_t len = strlen(base);
  if (len > 4 && strcmp(base + len - 4, ".csv") == 0)
    len -= 4;
  history_references(file, &a0, &a_inf, &W_inf);
  a0 *= u->sa;
  a_inf *= u->sa;
  W_inf *= u->sW;
  a_range(file, &a_lo, &a_hi);
  cycle_decades(file, &lo, &hi);
  step = (hi - lo + N_TIC_INTERVALS - 1) / N_TIC_INTERVALS;
  fputs("set terminal pngcairo noenhanced size 1000,450\nset output ", gp);
  quoted(gp, png);
  fputs("\nset datafile separator ','\nset multiplot layout 1,2 title ", gp);
  history_partial(file, partial, sizeof partial);
  title_of(gp, base, len, partial);
  fputs("\nset logscale x\nset xlabel 'N [cycles]'\nset grid\nunset key\n"
        "set rmargin 6\nset tmargin 3\nset offsets 0, 0, graph 0.05, graph 0.05\n"
        "finite(v) = (v > 0 && v < 1e300) ? v : NaN\n", gp);
  /* labels 1e0, 1e3, ... every step decades over whole decades */
  fprintf(gp, "set xrange [1e%d:1e%d]\nset xtics 1e%d, 1e%d\n"
          "set mxtics %d\nset format x '1e%%T'\n", lo, hi, lo, step,
          step == 1 ? 10 : step);
  fprintf(gp, "set ylabel 'a(N), contact half-width [%s]'\n"
          "set format y '%%.%dg'\n", u->a, axis_digits(a_lo, a_hi));
  /* without a_inf, a(0) is the lower line: a(N) grows from it */
  /* a(0) where a(N) has left it (the right end), a_inf where a(N) has not
   * reached it yet (the left end) */
  reference_label(gp, a0, "a(0)", a0 > a_inf, 1);
  reference_label(gp, a_inf, "a_inf", !(a0 > a_inf), 0);
  fputs("plot ", gp);
  quoted(gp, file);
  fprintf(gp, " skip 1 using (finite($1)):($2*%g) with linespoints pt 7",
          u->sa);
  reference(gp, a0);
  reference(gp, a_inf);
  fprintf(gp, "\nunset label\nset offsets 0, 0, graph 0.05, 0\n"
          "set format y '%% h'\nset ylabel '(1-gamma)W(N), one side [%s]'\n",
          u->W);
  reference_label(gp, W_inf, "(1-gamma)W_inf", 1, 0);
  fputs("plot ", gp);
  quoted(gp, file);
  fprintf(gp, " skip 1 using (finite($1)):($4*%g) with linespoints pt 7",
          u->sW);
  reference(gp, W_inf);
  fputs("\nunset multiplot\n", gp);
}

/* Distinguishable line colours (Okabe and Ito's), in turn. */
static const char *const COLOURS[] = {"#0072B2", "#D55E00", "#009E73",
                                      "#CC79A7", "#E69F00", "#56B4E9",
                                      "#000000", "#F0E442"};
#define N_COLOURS (sizeof COLOURS / sizeof COLOURS[0])

/* The case of a profile CSV's name <case>_N<N>.csv, <case>_steady.csv,
 * <case>_inf.csv: its length before the suffix (0 if it has none); the N
 * ("1e6", "steady", "inf") to n_text. */
static size_t profile_case(const char *base, char *n_text, size_t cap) {
  size_t len = strlen(base);
  const char *u = strrchr(base, '_');
  if (len < 4 || strcmp(base + len - 4, ".csv") != 0 || u == NULL)
    return 0;
  if (u[1] == 'N' && u + 2 < base + len - 4)
    snprintf(n_text, cap, "%.*s", (int)(base + len - 4 - u - 2), u + 2);
  else if (strcmp(u, "_steady.csv") == 0 || strcmp(u, "_inf.csv") == 0)
    snprintf(n_text, cap, "%.*s", (int)(base + len - 4 - u - 1), u + 1);
  else
    return 0;
  return (size_t)(u - base);
}

static const char *base_name(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash != NULL ? slash + 1 : path;
}

/* N as a legend says it: as written below 1e3, else to 3 digits with a
 * plain exponent (1000 -> 1e3, 316228 -> 3.16e5), one format for every
 * N of a plot; "inf" as it is. */
static void legend_N(char *n, size_t cap) {
  char *end, e[64];
  double v = strtod(n, &end);
  if (end == n || *end != '\0' || !(v >= 1e3) || !isfinite(v))
    return;
  snprintf(e, sizeof e, "%.3g", v); /* 1e+06, 3.16e+05 */
  char *x = strchr(e, 'e');
  if (x != NULL) {
    const char *digits = x + 1;
    while (*digits == '+' || *digits == '0') digits++;
    memmove(x + 1, digits, strlen(digits) + 1);
  }
  snprintf(n, cap, "%s", e);
}

/* The legend entry of profile file i: "N = 1e6", "steady state" ("case, N = 1e6" when
 * the files are of more than one case), the file's name if it is not
 * named as --csv-dir names them. */
static void profile_title(FILE *gp, const char *const *files,
                          const int *kind, size_t n, size_t i) {
  char text[300], n_i[64], n_j[64];
  const char *base = base_name(files[i]);
  size_t len = profile_case(base, n_i, sizeof n_i), j;
  int one_case = len > 0;
  legend_N(n_i, sizeof n_i);
  for (j = 0; j < n && one_case; j++) {
    const char *other = base_name(files[j]);
    if (kind[j] == FILE_PROFILE &&
        (profile_case(other, n_j, sizeof n_j) != len ||
         strncmp(other, base, len) != 0))
      one_case = 0;
  }
  /* the steady state's N is not in its file's name (the history has it) */
  const char *eq = strcmp(n_i, "steady") == 0 ? "" : "N = ";
  const char *st = *eq == '\0' ? " state" : "";
  if (len == 0)
    snprintf(text, sizeof text, "%s", base);
  else if (one_case)
    snprintf(text, sizeof text, "%s%s%s", eq, n_i, st);
  else
    snprintf(text, sizeof text, "%.*s, %s%s%s", (int)len, base, eq, n_i, st);
  quoted(gp, text);
}

static void profile_cases(const char *const *files, const int *kind,
                          size_t n, char *out, size_t cap);

/* Whether profile file i is of N = 0 (<case>_N0.csv). */
static int is_N0(const char *file) {
  char n_text[64];
  return profile_case(base_name(file), n_text, sizeof n_text) > 0 &&
         strcmp(n_text, "0") == 0;
}

/* A panel of the profile plot: column col of the profile CSV, its axis
 * label, unit and factor, the top of its axis (0: autoscaled). */
typedef struct {
  int col;
  const char *label, *unit;
  double scale, top;
} profile_panel;

/* One curve of panel pn of profile file i, in its colour; the N = 0
 * curve dashed. */
static void profile_curve(FILE *gp, const char *const *files,
                          const int *kind, size_t n, size_t i,
                          const profile_panel *pn, size_t colour,
                          const axis_units *u) {
  quoted(gp, files[i]);
  fprintf(gp, " skip 1 using ($1*%g):($%d*%g) with lines lw 2%s lc rgb "
          "'%s' title ", u->sx, pn->col, pn->scale,
          is_N0(files[i]) ? " dt 2" : "", COLOURS[colour % N_COLOURS]);
  profile_title(gp, files, kind, n, i);
}

/* The plot of one panel: every profile file, the N = 0 one last (on top
 * of the later ones). */
static void profile_panel_plot(FILE *gp, const char *const *files,
                               const int *kind, size_t n,
                               const profile_panel *pn, const axis_units *u) {
  size_t i, line, n0 = n, n0_colour = 0;
  int first = 1;
  /* the label says the axis cuts the peaks only if some value is above
   * its top */
  int cut = pn->top > 0 &&
            column_quantile(files, kind, n, pn->col, 1.0) > pn->top;
  if (pn->top > 0)
    fprintf(gp, "set yrange [0:%.17g]\n", pn->top * pn->scale);
  else
    fputs("set autoscale y\n", gp);
  fprintf(gp, "set ylabel '%s [%s]%s'\nplot ", pn->label, pn->unit,
          cut ? ", peaks above cut off" : "");
  for (i = 0, line = 0; i < n; i++) {
    if (kind[i] != FILE_PROFILE)
      continue;
    if (is_N0(files[i]) && n0 == n) { /* drawn last, on top */
      n0 = i;
      n0_colour = line++;
      continue;
    }
    if (!first)
      fputs(", ", gp);
    first = 0;
    profile_curve(gp, files, kind, n, i, pn, line++, u);
  }
  if (n0 < n) {
    if (!first)
      fputs(", ", gp);
    profile_curve(gp, files, kind, n, n0, pn, n0_colour, u);
  }
  fputc('\n', gp);
}

/* p and q above, s and w below; the key (one entry per N) under the lower
 * two. */
static void profile_script(FILE *gp, const char *png,
                           const char *const *files, const int *kind,
                           size_t n, const axis_units *u, double p_top,
                           double q_top, const plot_options *opt) {
  const profile_panel panels[4] = {
      {2, "p, contact pressure", u->p, u->sp, p_top},
      {3, "q, shear traction at Q = Q*", u->q, u->sq, q_top},
      {4, "s, slip amplitude", u->s, u->ss, 0.0},
      {5, "w, wear depth", u->w, u->sw, 0.0},
  };
  char cases[512];
  profile_cases(files, kind, n, cases, sizeof cases);
  fputs("set terminal pngcairo noenhanced size 1000,1000\nset output ", gp);
  quoted(gp, png);
  fputs("\nset datafile separator ','\nset multiplot layout 2,2 title ", gp);
  title_of(gp, cases, strlen(cases), "");
  fprintf(gp, "\nset xlabel 'x [%s]'\nset grid\n"
          "set key outside below horizontal maxcols 2 height 1.5\nset rmargin 8\nset tmargin 3\n"
          "set xlabel offset 0,0.5\n", u->x);
  double x_lo = opt->x_min, x_hi = opt->x_max, step, reach;
  if (isnan(opt->x_min)) {
    /* the contact and a little beyond: 1.2 times the widest a(N) */
    x_range(files, kind, n, &x_lo, &x_hi);
    reach = X_OVER_A * contact_reach(files, kind, n);
    if (reach > 0 && reach < fmax(fabs(x_lo), fabs(x_hi))) {
      x_hi = reach;
      x_lo = x_lo < 0 ? -reach : x_lo;
    }
  }
  x_lo *= u->sx;
  x_hi *= u->sx;
  fprintf(gp, "set xrange [%.10g:%.10g]\n", x_lo, x_hi);
  if ((step = x_tic_step(x_lo, x_hi)) > 0)
    fprintf(gp, "set xtics %.10g\n", step);
  for (size_t k = 0; k < 4; k++) {
    fputs(k < 2 ? "set key off\n" : "set key on\n", gp);
    profile_panel_plot(gp, files, kind, n, &panels[k], u);
  }
  fputs("unset multiplot\n", gp);
}

/* --p-max far above the largest pressure of the files (a unit slip: Pa
 * for a dimensionless case, ...), or far below the pressures (MPa, as the
 * axis of an SI case says, for Pa: 500 for 500 MPa): a warning on
 * stderr. */
#define P_MAX_FAR 10.0
#define P_MAX_FAR_BELOW 1e3
static void warn_p_max(const plot_options *opt, const char *const *files,
                       const int *kind, size_t n) {
  double p_top = column_quantile(files, kind, n, 2, 1.0);
  double p_most = column_quantile(files, kind, n, 2, P_QUANTILE);
  if (opt->p_max > 0 && opt->p_max < p_most / P_MAX_FAR_BELOW) {
    char fix[128] = "";
    if (opt->units == FW_UNITS_SI)
      snprintf(fix, sizeof fix, ", not in MPa as the axis (for %g MPa write "
               "--p-max %g)", opt->p_max, opt->p_max / UNITS[0].sp);
    fprintf(stderr, "fretwear: plot: warning: --p-max %g is %.3g times the "
            "99th percentile of the pressures of the files plotted, %g: "
            "nearly every pressure will be above the top of the axis; "
            "--p-max is in the case's stress unit (Pa in SI cases, "
            "p/(pi E*/2) in dimensionless ones)%s\n", opt->p_max,
            opt->p_max / p_most, p_most, fix);
    return;
  }
  if (!(opt->p_max > P_MAX_FAR * p_top) || !(p_top > 0))
    return;
  fprintf(stderr, "fretwear: plot: warning: --p-max %g is %.3g times the "
          "largest pressure of the files plotted, %g: the pressures will be "
          "a flat line at the bottom; check its unit, the case's stress unit "
          "(Pa in SI cases, p/(pi E*/2) in dimensionless ones)\n",
          opt->p_max, opt->p_max / p_top, p_top);
}

/* gnuplot, its stderr into log (NULL: ours), to write a script to. */
static FILE *start_gnuplot(FILE *log) {
  int saved = -1;
  FILE *gp;
  fflush(stderr);
  if (log != NULL && (saved = dup(2)) >= 0)
    dup2(fileno(log), 2);
  gp = popen("gnuplot", "w");
  if (saved >= 0) {
    dup2(saved, 2);
    close(saved);
  }
  return gp;
}

/* gnuplot ended with status rc (of pclose), not 0: why, into err; what it
 * wrote to log first to stderr, as it is (its warnings on a good plot,
 * "empty y range" and the like, are not shown). */
static void gnuplot_failed(int rc, FILE *log, const char *png, char *err,
                           size_t errlen) {
  char buf[4096];
  size_t got, shown = 0;
  if (WIFEXITED(rc) && WEXITSTATUS(rc) == 127) { /* the shell's "not found" */
    snprintf(err, errlen, "cannot run gnuplot, which makes the plots: is it "
             "installed (apt-get install gnuplot-nox)?");
    return;
  }
  if (log != NULL) {
    rewind(log);
    while ((got = fread(buf, 1, sizeof buf, log)) > 0)
      shown += fwrite(buf, 1, got, stderr);
  }
  snprintf(err, errlen, "gnuplot failed (%s %d) making %s%s",
           WIFEXITED(rc) ? "exit status" : "signal",
           WIFEXITED(rc) ? WEXITSTATUS(rc) : WIFSIGNALED(rc) ? WTERMSIG(rc)
                                                            : rc,
           png, shown > 0 ? " (gnuplot's messages above)" : "");
}

/* Run one gnuplot script into png (through a temporary name). */
static int run_gnuplot(const char *png, int is_history,
                       const char *const *files, const int *kind, size_t n,
                       size_t history, const plot_options *opt, char *err,
                       size_t errlen) {
  char tmp[4096];
  FILE *gp, *log;
  struct sigaction ignore, pipe_was;
  int fd, rc;
  if (output_foreign("the plot", png, FOREIGN_PLOT, err, errlen) != 0 ||
      out_make_parents(png, err, errlen) != 0)
    return -1;
  if (snprintf(tmp, sizeof tmp, "%s.tmp-XXXXXX", png) >= (int)sizeof tmp ||
      (fd = mkstemp(tmp)) < 0) {
    out_cannot_make(png, 0, errno, err, errlen);
    return -1;
  }
  close(fd);
  log = tmpfile();
  gp = start_gnuplot(log);
  if (gp == NULL) {
    unlink(tmp);
    snprintf(err, errlen, "cannot start gnuplot: %s", strerror(errno));
    if (log != NULL)
      fclose(log);
    return -1;
  }
  /* a gnuplot that is not there ends the pipe: its status says so, not a
   * SIGPIPE */
  memset(&ignore, 0, sizeof ignore);
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &pipe_was);
  if (is_history) {
    history_script(gp, tmp, files[history], units_of(opt->units));
  } else {
    double top = opt->p_max > 0 ? opt->p_max
                 : P_HEADROOM * column_quantile(files, kind, n, 2, P_QUANTILE);
    double q_top = P_HEADROOM * column_quantile(files, kind, n, 3, P_QUANTILE);
    warn_p_max(opt, files, kind, n);
    profile_script(gp, tmp, files, kind, n, units_of(opt->units),
                   isfinite(top) ? top : 0.0, isfinite(q_top) ? q_top : 0.0,
                   opt);
  }
  rc = pclose(gp);
  sigaction(SIGPIPE, &pipe_was, NULL);
  if (rc != 0) {
    unlink(tmp);
    gnuplot_failed(rc, log, png, err, errlen);
  }
  if (log != NULL)
    fclose(log);
  if (rc != 0)
    return -1;
  if (out_rename(tmp, png) != 0) {
    unlink(tmp);
    snprintf(err, errlen, "%s: %s", png, strerror(errno));
    return -1;
  }
  printf("%s\n", png);
  return 0;
}

/* --x-range that holds no point of the profile files (in the unit of the
 * files, not of the axis: 0.3:0.6 meant in mm of an SI case's axis): the
 * refusal, with the files' x range, into err; 0 if some x is in it. */
static int x_range_empty(const char *const *files, const int *kind,
                         size_t n, const plot_options *opt, char *err,
                         size_t errlen) {
  double lo, hi;
  const axis_units *u = units_of(opt->units);
  x_range(files, kind, n, &lo, &hi);
  if (isnan(opt->x_min) || !(lo <= hi) ||
      (opt->x_max >= lo && opt->x_min <= hi))
    return 0;
  if (opt->units == FW_UNITS_SI)
    snprintf(err, errlen, "--x-range %g:%g: no data lies in that range: the "
             "files' x is from %g to %g m; --x-range is in m, the unit of "
             "the files, not in mm as the axis (for %g to %g mm write "
             "--x-range %g:%g)", opt->x_min, opt->x_max, lo, hi, opt->x_min,
             opt->x_max, opt->x_min / u->sx, opt->x_max / u->sx);
  else if (opt->units == FW_UNITS_DIMENSIONLESS)
    snprintf(err, errlen, "--x-range %g:%g: no data lies in that range: the "
             "files' x is from %g to %g R; --x-range is in R, the unit of "
             "the files", opt->x_min, opt->x_max, lo, hi);
  else
    snprintf(err, errlen, "--x-range %g:%g: no data lies in that range: the "
             "files' x is from %g to %g; --x-range is in the unit of the "
             "files' x (m in SI cases, R in dimensionless ones)", opt->x_min,
             opt->x_max, lo, hi);
  return -1;
}

/* Without --out, the history plot is named after its CSV: DIR/h.csv gives
 * DIR/h.png. */
static void history_png(const char *file, char *png, size_t cap) {
  size_t len = strlen(file);
  if (len > 4 && strcmp(file + len - 4, ".csv") == 0)
    len -= 4;
  snprintf(png, cap, "%.*s.png", (int)len, file);
}

/* The cases of the profile files, "case" or "a+b": each file named as
 * --csv-dir names them counts with its case, any other with its name less
 * .csv. */
static void profile_cases(const char *const *files, const int *kind,
                          size_t n, char *out, size_t cap) {
  size_t used = 0, i, j;
  char n_text[64];
  out[0] = '\0';
  for (i = 0; i < n; i++) {
    const char *base;
    size_t len;
    int seen = 0;
    if (kind[i] != FILE_PROFILE)
      continue;
    base = base_name(files[i]);
    len = profile_case(base, n_text, sizeof n_text);
    if (len == 0)
      len = strlen(base) > 4 ? strlen(base) - 4 : strlen(base);
    for (j = 0; j < i && !seen; j++) { /* a case already named */
      const char *other = base_name(files[j]);
      size_t olen = profile_case(other, n_text, sizeof n_text);
      if (olen == 0)
        olen = strlen(other) > 4 ? strlen(other) - 4 : strlen(other);
      seen = kind[j] == FILE_PROFILE && olen == len &&
             strncmp(other, base, len) == 0;
    }
    if (seen)
      continue;
    if (used > 0 && used + 1 < cap)
      used += (size_t)snprintf(out + used, cap - used, "+");
    if (used < cap)
      used += (size_t)snprintf(out + used, cap - used, "%.*s", (int)len, base);
  }
}

/* Without --out, the profile plot is named after the cases of the files,
 * in the first profile file's directory: DIR/case_N0.csv, ... give
 * DIR/case-profiles.png; files of two cases DIR/a+b-profiles.png. */
static void profiles_png(const char *const *files, const int *kind, size_t n,
                         char *png, size_t cap) {
  char cases[2048];
  size_t i = 0;
  while (i < n && kind[i] != FILE_PROFILE)
    i++;
  profile_cases(files, kind, n, cases, sizeof cases);
  snprintf(png, cap, "%.*s%s-profiles.png",
           i < n ? (int)(base_name(files[i]) - files[i]) : 0,
           i < n ? files[i] : "", cases);
}

/* The length of --out's PREFIX without the extension of its last part
 * (x.png and x.csv give x-history.png, not x.png-history.png; a name
 * that starts with its only '.', as .plots, keeps it). */
static int prefix_length(const char *prefix) {
  const char *slash = strrchr(prefix, '/');
  const char *base = slash != NULL ? slash + 1 : prefix;
  const char *dot = strrchr(base, '.');
  return (int)(dot != NULL && dot != base ? (size_t)(dot - prefix)
                                          : strlen(prefix));
}

int plot_files(const char *const *files, size_t n, const plot_options *opt,
               char *err, size_t errlen) {
  const char *prefix = opt->prefix;
  char png[4200];
  int *kind = calloc(n, sizeof *kind);
  size_t i, history = n, profiles = 0;
  int rc = 0;
  if (kind == NULL) {
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  for (i = 0; i < n && rc == 0; i++) {
    kind[i] = file_kind(files[i], err, errlen);
    if (kind[i] < 0)
      rc = -1;
    else if (kind[i] == FILE_PROFILE)
      profiles++;
    else if (history < n) {
      snprintf(err, errlen, "%s: one history CSV at a time (%s is one)",
               files[i], files[history]);
      rc = -1;
    } else
      history = i;
  }
  if (rc == 0 && profiles > 0)
    rc = x_range_empty(files, kind, n, opt, err, errlen);
  if (rc == 0 && history < n) {
    if (prefix != NULL)
      snprintf(png, sizeof png, "%.*s-history.png", prefix_length(prefix),
               prefix);
    else
      history_png(files[history], png, sizeof png);
    rc = run_gnuplot(png, 1, files, kind, n, history, opt, err, errlen);
  }
  if (rc == 0 && profiles > 0) {
    if (prefix != NULL)
      snprintf(png, sizeof png, "%.*s-profiles.png", prefix_length(prefix),
               prefix);
    else
      profiles_png(files, kind, n, png, sizeof png);
    rc = run_gnuplot(png, 0, files, kind, n, history, opt, err, errlen);
  }
  free(kind);
  return rc;
}
