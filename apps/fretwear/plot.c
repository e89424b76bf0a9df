/*
 * Plots of the CSV outputs through gnuplot (plot.h). Each file is told by
 * its header line (the history CSV's or the profile CSV's); gnuplot writes
 * each PNG to a temporary name, renamed once gnuplot has finished well.
 */
#include "plot.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fretwear.h"
#include "output.h"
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
  if (fgets(line, sizeof line, fp) != NULL) {
    line[strcspn(line, "\r\n")] = '\0';
    if (strcmp(line, HISTORY_HEADER) == 0)
      kind = FILE_HISTORY;
    else if (strcmp(line, PROFILE_HEADER) == 0)
      kind = FILE_PROFILE;
  }
  fclose(fp);
  if (kind < 0)
    snprintf(err, errlen, "%s: not a fretwear history CSV (--history) or "
             "profile CSV (--csv-dir)", path);
  return kind;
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

static void history_script(FILE *gp, const char *png, const char *file) {
  fputs("set terminal pngcairo noenhanced size 1000,450\nset output ", gp);
  quoted(gp, png);
  fprintf(gp, "\nset datafile separator ','\nset multiplot layout 1,2 "
          "title 'fretwear %s'\n", fw_version_string());
  fputs("set logscale x\nset xlabel 'N (cycles)'\nset grid\nunset key\n"
        "finite(v) = (v > 0 && v < 1e300) ? v : NaN\n"
        "set ylabel 'a(N): half-width of the contact'\nplot ", gp);
  quoted(gp, file);
  fputs(" skip 1 using (finite($1)):2 with linespoints pt 7\n"
        "set ylabel '(1-gamma) W(N): worn area, one side'\nplot ", gp);
  quoted(gp, file);
  fputs(" skip 1 using (finite($1)):4 with linespoints pt 7\n"
        "unset multiplot\n", gp);
}

static void profile_script(FILE *gp, const char *png,
                           const char *const *files, const int *kind,
                           size_t n) {
  size_t i;
  int col, first;
  fputs("set terminal pngcairo noenhanced size 1000,450\nset output ", gp);
  quoted(gp, png);
  fprintf(gp, "\nset datafile separator ','\nset multiplot layout 1,2 "
          "title 'fretwear %s'\n", fw_version_string());
  fputs("set xlabel 'x'\nset xtics rotate by -30\nset grid\n"
        "set key top left\n", gp);
  for (col = 2; col <= 5; col += 3) {
    fputs(col == 2 ? "set ylabel 'p: contact pressure'\nplot "
                   : "set ylabel 'w: wear depth'\nplot ",
          gp);
    first = 1;
    for (i = 0; i < n; i++) {
      const char *base = strrchr(files[i], '/');
      if (kind[i] != FILE_PROFILE)
        continue;
      if (!first)
        fputs(", ", gp);
      first = 0;
      quoted(gp, files[i]);
      fprintf(gp, " skip 1 using 1:%d with lines title ", col);
      quoted(gp, base != NULL ? base + 1 : files[i]);
    }
    fputc('\n', gp);
  }
  fputs("unset multiplot\n", gp);
}

/* Run one gnuplot script into png (through a temporary name). */
static int run_gnuplot(const char *png, int is_history,
                       const char *const *files, const int *kind, size_t n,
                       size_t history, char *err, size_t errlen) {
  char tmp[4096];
  FILE *gp;
  int fd, rc;
  if (snprintf(tmp, sizeof tmp, "%s.tmp-XXXXXX", png) >= (int)sizeof tmp ||
      (fd = mkstemp(tmp)) < 0) {
    snprintf(err, errlen, "%s: cannot write there: %s", png,
             strerror(errno));
    return -1;
  }
  close(fd);
  gp = popen("gnuplot 2>/dev/null", "w");
  if (gp == NULL) {
    unlink(tmp);
    snprintf(err, errlen, "cannot start gnuplot: %s", strerror(errno));
    return -1;
  }
  if (is_history)
    history_script(gp, tmp, files[history]);
  else
    profile_script(gp, tmp, files, kind, n);
  rc = pclose(gp);
  if (rc != 0) {
    unlink(tmp);
    snprintf(err, errlen, "gnuplot failed (status %d) making %s: is "
             "gnuplot installed (apt-get install gnuplot-nox)?", rc, png);
    return -1;
  }
  if (out_rename(tmp, png) != 0) {
    unlink(tmp);
    snprintf(err, errlen, "%s: %s", png, strerror(errno));
    return -1;
  }
  printf("%s\n", png);
  return 0;
}

int plot_files(const char *const *files, size_t n, const char *prefix,
               char *err, size_t errlen) {
  char stem[4096], png[4200];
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
  if (rc == 0 && prefix != NULL) {
    snprintf(stem, sizeof stem, "%s", prefix);
  } else if (rc == 0) { /* DIR/fretwear, DIR the first file's directory */
    const char *slash = strrchr(files[0], '/');
    snprintf(stem, sizeof stem, "%.*sfretwear",
             slash != NULL ? (int)(slash - files[0] + 1) : 0, files[0]);
  }
  if (rc == 0 && history < n) {
    snprintf(png, sizeof png, "%s-history.png", stem);
    rc = run_gnuplot(png, 1, files, kind, n, history, err, errlen);
  }
  if (rc == 0 && profiles > 0) {
    snprintf(png, sizeof png, "%s-profiles.png", stem);
    rc = run_gnuplot(png, 0, files, kind, n, history, err, errlen);
  }
  free(kind);
  return rc;
}
