/*
 * Case files of the fretwear CLI: an INI file with a [case] section (the
 * physical parameters, in one unit system) and a [solver] section (mesh,
 * report list and cycle-block controls), read with libinih.
 */
#ifndef FRETWEAR_CLI_CASE_FILE_H
#define FRETWEAR_CLI_CASE_FILE_H

#include <stddef.h>
#include <stdio.h>

#include "fretwear.h"
#include "profile_input.h"
#include "table_spike.h"

/* The largest cycle count a run goes to (report entries, steady, the
 * --N of stress and fatigue). */
#define CASE_MAX_N 1e15

/* Size of the error buffers the CLI passes around. */
#define CLI_ERR_LEN 512

/* A [case] or [solver] number as read, for the JSON echo. */
typedef struct {
  const char *name; /* fw_param_name: static */
  double value;
  int line;
} case_input;

/* Most numbers a case file can give (every fw_param key). */
#define CASE_MAX_INPUTS 32

/* What a profile table spans, after x_unit, f_unit, symmetrize, smooth
 * and monotone (the case's length unit), and how it was made, for
 * messages. */
typedef struct {
  double x_max;   /* the last x */
  double f_rise;  /* f(x_max) - f(0) */
  double x_flat;  /* the last x with f = f(0) */
  double x_scale, f_scale; /* x_unit, f_unit in m (1 if not given) */
  int monotone;   /* monotone = yes */
  double monotone_step; /* the largest change monotone made to f */
  double smooth;  /* smooth = cutoff, in the unit of x (0: none) */
  double spacing; /* mean spacing of the points as read, unit of x */
  int outlier_line; /* the file's line of the point whose f is farthest
                       from the mean of its two neighbours (0: none) */
  double outlier_x, outlier_f, outlier_off; /* that point's x, f and f less
                       the mean of its neighbours, in the file's units */
  table_spike spike; /* a point far off the others (table_spike.h) */
  table_footer footer; /* lines after the last point, skipped */
  int reversed;   /* x fell from point to point: read in reverse order */
  char file[2048]; /* table = FILE as opened (relative to the case file's
                      directory); "" for the inline lists */
} case_table;

/* Most distinct keys a case file can give (every section). */
#define CASE_MAX_KEYS 64

/* Where a key of the case file is: its section, name and first line. */
typedef struct {
  char section[16], name[32];
  int line;
} case_key_line;

typedef struct {
  const char *path;      /* the case file as given (not owned), for
                            messages */
  char name[256];        /* file name without directory and extension */
  fw_units units;        /* from [case] units (default dimensionless) */
  fw_params *prm;        /* owned; every [case] key and [solver] nodes */
  int has_mu;            /* mu given: sigma_xx can be computed */
  double *report;        /* report cycle counts, ascending, whole numbers */
  size_t n_report;
  int report_steady;     /* report also the end of the running-in */
  int report_inf;        /* report also the asymptotic state N = infinity */
  int profile_table;     /* profile = table */
  case_table table;      /* profile = table: what it spans */
  case_input inputs[CASE_MAX_INPUTS]; /* the numbers as read */
  size_t n_inputs;
  case_key_line key_lines[CASE_MAX_KEYS]; /* every key given, for messages */
  size_t n_key_lines;
  int adaptive;          /* stepping = adaptive (default): fw_advance */
  int mesh_error;        /* mesh_error = yes: estimate it at every report */
  int nodes_auto;        /* nodes = auto: n chosen for mesh_tol (run.c);
                            implies mesh_error */
  double mesh_tol;       /* relative mesh error of a(N), W(N) (default
                            1e-3; given: > 0, < 1, only with nodes = auto) */
  double dN_ratio;       /* stepping = growing: dN = max(1, dN_ratio * N) */
  double dN_max;         /* upper bound of dN (HUGE_VAL: none) */
  int scheme;            /* fw_scheme of the blocks (default BDF2) */
} case_file;

/* Read and check a case file. On success fills *cf (free with
 * case_file_free) and returns 0; on failure returns -1, leaves *cf empty and
 * writes the reason (with the line where there is one) to err. */
int case_file_read(const char *path, case_file *cf, char *err, size_t errlen);

/* The same from an open stream; path only names the case (its file stem). */
int case_file_read_stream(FILE *fp, const char *path, case_file *cf,
                          char *err, size_t errlen);

/* Free what case_file_read allocated; an empty or zeroed *cf is fine. */
void case_file_free(case_file *cf);

/* How the file was read where the user did not say so, as notes
 * "fretwear: <path>: note: ..." to fp: a profile table read in reverse
 * order (its x fell from point to point), lines after its last point that
 * are no points, skipped. */
void case_file_notes(const case_file *cf, FILE *fp);

/* How many records a run of cf makes: N = 0, every report entry. */
size_t case_file_n_records(const case_file *cf);

/* The line of key name in section ("case", "solver", "profile",
 * "fatigue"; NULL: any section) where the file gives it; 0 if it does
 * not. */
int case_file_key_line(const case_file *cf, const char *section,
                       const char *name);

/* A message about the keys of the file, as the library or a check words it
 * ("Q_star = 300000 must be < mu P = ...", "[fatigue] L = ...", "nodes =
 * 20 is too few ..."), made to name the file's line of the key it starts
 * with: "line 14: Q_star = ...". A value the library wrote at full
 * precision is written as in the file (0.59999999999999998 as 0.6). A
 * message that starts with no key of the file, or already with "line ",
 * is left as it is. A required key that is missing gets the line to add:
 * "gamma is missing (...): add to [case] a line such as gamma = 0 ...",
 * and so does every other missing one ("; also mu is missing ..."), found
 * by giving cf's parameter set the example values (the case is refused).
 * Q_star >= mu P by a factor over 100 gets the fix of a P in N/mm. */
void case_file_locate(const case_file *cf, char *msg, size_t cap);

/* "dimensionless" or "si". */
const char *case_file_units_name(fw_units units);

#endif /* FRETWEAR_CLI_CASE_FILE_H */
