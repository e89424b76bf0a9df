/*
 * The refusal of a table case in the table's words (table_hint.h).
 *
 * Units are guessed from sizes: a contact pad's table reaches between
 * PAD_X_MIN and PAD_X_MAX (m), and its f rises over it with a mean slope
 * between SLOPE_MIN and SLOPE_MAX (the half-space theory needs small
 * slopes). Of the units m, mm and um the one that puts the table nearest
 * the middle of these ranges (on a log scale) is named when it is not the
 * unit given.
 */
#include "table_hint.h"
#include "table_length.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "smooth_advice.h"

#define PAD_X_MIN 2e-5
#define PAD_X_MAX 0.05
#define SLOPE_MIN 1e-4
#define SLOPE_MAX 0.3

static const char *const UNIT_NAME[3] = {"m", "mm", "um"};
static const double UNIT_SCALE[3] = {1.0, 1e-3, 1e-6};

/* The unit (index) that puts raw * unit / base nearest the log middle of
 * [lo, hi], among those inside it; -1 if none is. */
static int likely_unit(double raw, double base, double lo, double hi) {
  int best = -1;
  double mid = 0.5 * (log10(lo) + log10(hi)), dist = HUGE_VAL;
  for (int u = 0; u < 3; u++) {
    double v = raw * UNIT_SCALE[u] / base;
    if (v >= lo && v <= hi && fabs(log10(v) - mid) < dist) {
      dist = fabs(log10(v) - mid);
      best = u;
    }
  }
  return best;
}

static int unit_of(double scale) {
  for (int u = 0; u < 3; u++)
    if (scale == UNIT_SCALE[u]) return u;
  return 0;
}

/* Replace the first from in msg by to, if it fits. */
static void replace(char *msg, size_t cap, const char *from, const char *to) {
  char *at = strstr(msg, from);
  size_t lf = strlen(from), lt = strlen(to), rest;
  if (at == NULL || strlen(msg) - lf + lt + 1 > cap) return;
  rest = strlen(at + lf) + 1;
  memmove(at + lt, at + lf, rest);
  memcpy(at, to, lt);
}

static void append(char *msg, size_t cap, const char *text) {
  size_t n = strlen(msg);
  if (n + 1 < cap) snprintf(msg + n, cap - n, "%s", text);
}

/* text before msg, if it fits. */
static void prepend(char *msg, size_t cap, const char *text) {
  size_t lm = strlen(msg), lt = strlen(text);
  if (lm + lt + 1 > cap) return;
  memmove(msg + lt, msg, lm + 1);
  memcpy(msg, text, lt);
}

/* "12.5 mm = 0.0125 m" for a length in m of a column in the unit scale
 * (x_scale or f_scale) other than m; "0.0125 m"; "0.3 R". */
static void length(const case_file *cf, double x, double scale, char *buf,
                   size_t cap) {
  table_length(cf->units == FW_UNITS_SI, x, scale, 4, buf, cap);
}

/* The refusal of a table that ends before the contact does: said first
 * as such, with units; a unit hint only where the warning before the run
 * gave one (a table that is no pad in the units given). 1 if msg was
 * that refusal. */
static int truncated(const case_file *cf, char *msg, size_t cap) {
  const char *at = strstr(msg, "the profile table ends at x = ");
  double end, need, times, a_inf;
  char e[64], n[64], a[64], text[2 * CLI_ERR_LEN], fix[CLI_ERR_LEN];
  if (at == NULL ||
      sscanf(at, "the profile table ends at x = %lf, the case needs it to "
                 "x = %lf (%lf a_inf; a_inf = %lf)", &end, &need, &times,
             &a_inf) != 4)
    return 0;
  length(cf, end, cf->table.x_scale, e, sizeof e);
  length(cf, need, cf->table.x_scale, n, sizeof n);
  length(cf, a_inf, cf->table.x_scale, a, sizeof a);
  snprintf(text, sizeof text, "the table may be truncated, or only a part "
           "of the trace: it ends at x = %s from its centre, and the case "
           "needs x up to %s (%.3g a_inf%s; a_inf = %s, the contact's final "
           "half-width estimated from the table as given, continued past "
           "its end with its last slope): give the trace over the whole "
           "contact and beyond",
           e, n, times, times < 1.0499 ? ", that is 2 a_inf - a(0), below "
           "1.05 a_inf when the contact widens little" : "", a);
  if (table_unit_fix(cf, 1, fix, sizeof fix)) {
    append(text, sizeof text, "; also, ");
    append(text, sizeof text, fix);
  }
  /* the library's sentence, in R or m without units, said above */
  const char *close = strchr(at, ')');
  if (close != NULL)
    memmove((char *)at, close + 1, strlen(close + 1) + 1);
  prepend(msg, cap, text);
  return 1;
}

/* The table file's most suspicious point appended to a stepping failure:
 * its line, x and f in the file's units. */
static void outlier(const case_file *cf, char *msg, size_t cap) {
  const case_table *t = &cf->table;
  int si = cf->units == FW_UNITS_SI;
  const char *xu = si ? UNIT_NAME[unit_of(t->x_scale)] : "R";
  const char *fu = si ? UNIT_NAME[unit_of(t->f_scale)] : "R";
  char text[CLI_ERR_LEN];
  snprintf(text, sizeof text, "; the table's most suspicious point is at "
           "%.200s, line %d: x = %.6g %s, f = %.6g %s, %.3g %s %s the mean of "
           "its two neighbours (an outlier of a trace can stop the "
           "stepping: check that point%s)", t->file, t->outlier_line,
           t->outlier_x, xu, t->outlier_f, fu, fabs(t->outlier_off), fu,
           t->outlier_off < 0 ? "below" : "above",
           t->monotone ? "" : ", or filter the trace with smooth = CUTOFF "
                              "in [profile]");
  append(msg, cap, text);
}

void table_hint(const case_file *cf, double slip, char *msg, size_t cap) {
  const case_table *t = &cf->table;
  int si = cf->units == FW_UNITS_SI;
  char text[2 * CLI_ERR_LEN], x_max[64], f_rise[64], step[64];
  if (!cf->profile_table) return;
  replace(msg, cap, "the rounded edge a(0) - d", "the stretch from the end of "
          "the table's flat centre to a(0) is");
  replace(msg, cap, " (a larger P or a smaller d widens it)",
          " (a larger P widens it)");
  if (t->monotone && (strncmp(msg, "the stepping", 12) == 0 ||
                      strstr(msg, "even blocks of") != NULL ||
                      strstr(msg, "the initial contact") != NULL)) {
    /* the stepping, or the contact at N = 0, gave up on the staircase of
     * an isotonic fit (more nodes resolve the steps no better) */
    replace(msg, cap, "; try more nodes", "");
    length(cf, t->monotone_step, t->f_scale, step, sizeof step);
    if (t->smooth > 0)
      snprintf(text, sizeof text, "; the trace was filtered with smooth = "
               "%g and made non-decreasing (steps up to %s): a longer "
               "cutoff (smooth in [profile]) rounds the steps more",
               t->smooth, step);
    else {
      char advice[CLI_ERR_LEN];
      smooth_advice(t->spacing, si ? slip / t->x_scale : slip,
                    si ? (t->x_scale == 1.0 ? " m" : t->x_scale == 1e-3
                                                         ? " mm" : " um")
                       : " R",
                    advice, sizeof advice);
      snprintf(text, sizeof text, "; monotone = yes made the noise of the "
               "trace into steps (up to %s), which the %s cannot follow: %s",
               step, strstr(msg, "the initial contact") != NULL
                         ? "contact solution at N = 0" : "stepping",
               advice);
    }
    append(msg, cap, text);
  }
  if (t->outlier_line > 0 &&
      strncmp(msg, "the stepping", 12) == 0)
    outlier(cf, msg, cap);
  length(cf, t->x_max, t->x_scale, x_max, sizeof x_max);
  length(cf, t->f_rise, t->f_scale, f_rise, sizeof f_rise);
  snprintf(text, sizeof text, "; the profile table spans x = 0 to %s and "
           "f = 0 to %s above its centre", x_max, f_rise);
  append(msg, cap, text);
  if (t->x_flat > 0 && !t->monotone && !(t->smooth > 0)) {
    /* a table as given (a fit's first step is no flat) */
    length(cf, t->x_flat, t->x_scale, x_max, sizeof x_max);
    snprintf(text, sizeof text, ", flat (f = f(0)) up to x = %s", x_max);
    append(msg, cap, text);
  }
  if (truncated(cf, msg, cap))
    return;
  if (table_unit_fix(cf, 0, text, sizeof text)) {
    /* the likelier cause: said first, before the advice of the refusal
     * (more nodes, ...) */
    append(text, sizeof text, ", which would explain this: ");
    prepend(msg, cap, text);
  }
}

int table_unit_fix(const case_file *cf, int outside_only, char *text,
                   size_t cap) {
  const case_table *t = &cf->table;
  char part[128];
  if (!cf->profile_table || cf->units != FW_UNITS_SI) return 0;
  /* x: the size of a pad; f: a small mean slope over the x so found. */
  int ux = unit_of(t->x_scale), uf = unit_of(t->f_scale);
  int gx = likely_unit(t->x_max / t->x_scale, 1.0, PAD_X_MIN, PAD_X_MAX);
  double x_m = gx >= 0 ? t->x_max / t->x_scale * UNIT_SCALE[gx] : t->x_max;
  int gf = t->f_rise > 0 ? likely_unit(t->f_rise / t->f_scale, x_m,
                                       SLOPE_MIN, SLOPE_MAX)
                         : -1;
  int fix_x = gx >= 0 && gx != ux, fix_f = gf >= 0 && gf != uf;
  if (outside_only) {
    /* only a unit whose table is no pad at all; f's slope over x as given
     * unless x's unit is named too */
    fix_x = fix_x && !(t->x_max >= PAD_X_MIN && t->x_max <= PAD_X_MAX);
    if (!fix_x) {
      x_m = t->x_max;
      gf = t->f_rise > 0 ? likely_unit(t->f_rise / t->f_scale, x_m,
                                       SLOPE_MIN, SLOPE_MAX)
                         : -1;
      fix_f = gf >= 0 && gf != uf;
    }
    fix_f = fix_f && !(t->f_rise / x_m >= SLOPE_MIN &&
                       t->f_rise / x_m <= SLOPE_MAX);
  }
  if (!fix_x && !fix_f) return 0;
  snprintf(text, cap, "for the size of a contact pad");
  if (fix_x) {
    snprintf(part, sizeof part, ", x looks like %s (%s%s)", UNIT_NAME[gx],
             gx == 0 ? "remove x_unit" : "write x_unit = ",
             gx == 0 ? "" : UNIT_NAME[gx]);
    append(text, cap, part);
  }
  if (fix_f) {
    snprintf(part, sizeof part, "%s %s (%s%s)",
             fix_x ? " and f like" : ", f looks like", UNIT_NAME[gf],
             gf == 0 ? "remove f_unit" : "write f_unit = ",
             gf == 0 ? "" : UNIT_NAME[gf]);
    append(text, cap, part);
  }
  append(text, cap, " in [profile]");
  return 1;
}
