/*
 * The JSON summary (cJSON) and the history CSV of a run (summary.h).
 */
#include "summary.h"
#include "number_format.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "derived.h"
#include "fretwear.h"
#include "keys.h"

/* ------------------------------------------------------------ JSON */

/* Number members named names[i] with values[i]; 0 on success. */
static int add_numbers(cJSON *obj, const char *const *names,
                       const double *values, size_t n) {
  size_t i;
  for (i = 0; i < n; i++)
    if (cJSON_AddNumberToObject(obj, names[i], values[i]) == NULL)
      return -1;
  return 0;
}

static int add_history(cJSON *root, const run_result *res) {
  static const char *const names[] = {
      "N",           "a",           "W",           "W_removed",
      "p_max",       "wall_s",      "a_err_time",  "W_err_time",
      "W_removed_err_time",         "p_max_err_time",
      "a_err_mesh",  "W_err_mesh",  "W_removed_err_mesh", "p_max_err_mesh",
      "wear_depth",  "scar_width"};
  cJSON *arr = cJSON_AddArrayToObject(root, "history");
  size_t k;
  if (arr == NULL)
    return -1;
  for (k = 0; k < res->n_history; k++) {
    const run_record *h = &res->history[k];
    const double values[] = {
        h->N,           h->a,           h->W,           h->W_removed,
        h->p_max,       h->wall_s,      h->err_time[0], h->err_time[1],
        h->err_time[2], h->err_time[3], h->err_mesh[0], h->err_mesh[1],
        h->err_mesh[2], h->err_mesh[3], h->wear_depth,  h->scar_width};
    cJSON *item = cJSON_CreateObject();
    if (item == NULL)
      return -1;
    if (!cJSON_AddItemToArray(arr, item)) {
      cJSON_Delete(item);
      return -1;
    }
    if (cJSON_AddStringToObject(item, "state",
                                run_record_kind_name(h->kind)) == NULL ||
        add_numbers(item, names, values, sizeof values / sizeof values[0]))
      return -1;
  }
  return 0;
}

/* "report": {"value": [100, 1000, "steady", "inf"], "unit": "cycles"}. */
static int add_report(cJSON *obj, const case_file *cf) {
  cJSON *item = cJSON_AddObjectToObject(obj, "report");
  cJSON *list = item != NULL ? cJSON_AddArrayToObject(item, "value") : NULL;
  size_t i;
  if (list == NULL ||
      cJSON_AddStringToObject(item, "unit", "cycles") == NULL)
    return -1;
  for (i = 0; i < cf->n_report; i++)
    if (!cJSON_AddItemToArray(list, cJSON_CreateNumber(cf->report[i])))
      return -1;
  if ((cf->report_steady &&
       !cJSON_AddItemToArray(list, cJSON_CreateString("steady"))) ||
      (cf->report_inf &&
       !cJSON_AddItemToArray(list, cJSON_CreateString("inf"))))
    return -1;
  return 0;
}

/* "inputs": {"E": {"value": 2.1e11, "unit": "Pa"}, ...} as read. */
static int add_inputs(cJSON *root, const case_file *cf) {
  cJSON *obj = cJSON_AddObjectToObject(root, "inputs");
  int system = cf->units == FW_UNITS_SI ? KEY_SI : KEY_DIMLESS;
  size_t i;
  if (obj == NULL)
    return -1;
  for (i = 0; i < cf->n_inputs; i++) {
    cJSON *item = cJSON_AddObjectToObject(obj, cf->inputs[i].name);
    if (item == NULL ||
        cJSON_AddNumberToObject(item, "value", cf->inputs[i].value) == NULL ||
        cJSON_AddStringToObject(item, "unit",
                                key_unit(cf->inputs[i].name, system)) == NULL)
      return -1;
  }
  return add_report(obj, cf);
}

/* "warnings": ["line 6: ...", ...], one a line of warnings (may be NULL). */
static int add_warnings(cJSON *root, const char *warnings) {
  cJSON *arr = cJSON_AddArrayToObject(root, "warnings");
  const char *at = warnings;
  if (arr == NULL)
    return -1;
  while (at != NULL && *at != '\0') {
    size_t len = strcspn(at, "\n");
    char *text = malloc(len + 1);
    cJSON *item;
    if (text == NULL)
      return -1;
    memcpy(text, at, len);
    text[len] = '\0';
    item = cJSON_CreateString(text);
    free(text);
    if (!cJSON_AddItemToArray(arr, item)) {
      cJSON_Delete(item);
      return -1;
    }
    at += len + (at[len] == '\n');
  }
  return 0;
}

static int add_derived(cJSON *root, const case_file *cf) {
  derived_set d;
  cJSON *obj = cJSON_AddObjectToObject(root, "derived");
  derived_compute(cf, &d);
  return obj == NULL ? -1 : add_numbers(obj, d.name, d.value, d.n);
}

/* The unit of every number of the JSON but the inputs (which carry their
 * own): "output_units", {"a0": "m", ..., "history": {"a": "m", ...},
 * "derived": {"P_bar": "-", ..., "E_star": "Pa"}} in the case's system
 * (SI: m, m^2 (m^3/m), Pa; dimensionless: R, R^2, pi E* over 2). */
enum { U_LENGTH, U_AREA, U_STRESS, U_CYCLES, U_SECONDS, U_COUNT, U_RATIO };

static const char *unit_name(int kind, fw_units units) {
  static const char *const si[] = {"m", "m^2", "Pa", "cycles", "s", "-",
                                   "-"};
  static const char *const dimless[] = {"R", "R^2", "pi E*/2", "cycles", "s",
                                        "-", "-"};
  return units == FW_UNITS_SI ? si[kind] : dimless[kind];
}

typedef struct {
  const char *name;
  int kind;
} unit_entry;

static int add_units(cJSON *obj, const unit_entry *e, size_t n,
                     fw_units units) {
  for (size_t i = 0; i < n; i++)
    if (cJSON_AddStringToObject(obj, e[i].name, unit_name(e[i].kind, units)) ==
        NULL)
      return -1;
  return 0;
}

static int add_output_units(cJSON *root, const case_file *cf) {
  static const unit_entry top[] = {
      {"nodes", U_COUNT},  {"a0", U_LENGTH},     {"a0_discrete", U_LENGTH},
      {"c_star", U_LENGTH}, {"a_inf", U_LENGTH}, {"W_inf", U_AREA},
      {"W_removed_inf", U_AREA}, {"steps", U_COUNT},
      {"rejected_steps", U_COUNT}, {"N_steady", U_CYCLES},
      {"mesh_tol", U_RATIO}};
  static const unit_entry hist[] = {
      {"N", U_CYCLES},          {"a", U_LENGTH},
      {"W", U_AREA},            {"W_removed", U_AREA},
      {"p_max", U_STRESS},      {"wall_s", U_SECONDS},
      {"wear_depth", U_LENGTH}, {"scar_width", U_LENGTH},
      {"a_err_time", U_LENGTH}, {"W_err_time", U_AREA},
      {"W_removed_err_time", U_AREA}, {"p_max_err_time", U_STRESS},
      {"a_err_mesh", U_LENGTH}, {"W_err_mesh", U_AREA},
      {"W_removed_err_mesh", U_AREA}, {"p_max_err_mesh", U_STRESS}};
  cJSON *obj = cJSON_AddObjectToObject(root, "output_units");
  cJSON *h = obj != NULL ? cJSON_AddObjectToObject(obj, "history") : NULL;
  cJSON *dv = h != NULL ? cJSON_AddObjectToObject(obj, "derived") : NULL;
  derived_set d;
  if (dv == NULL)
    return -1;
  derived_compute(cf, &d);
  for (size_t i = 0; i < d.n; i++)
    if (cJSON_AddStringToObject(dv, d.name[i],
                                strcmp(d.name[i], "E_star") == 0 ? "Pa"
                                                                 : "-") == NULL)
      return -1;
  return add_units(obj, top, sizeof top / sizeof *top - !cf->nodes_auto,
                   cf->units) ||
         add_units(h, hist, sizeof hist / sizeof *hist, cf->units);
}

/* "notes": what a number of the JSON is not, in words (of the inf
 * state only with report entry inf). */
static int add_notes(cJSON *root, const case_file *cf) {
  cJSON *obj = cJSON_AddObjectToObject(root, "notes");
  return obj == NULL ||
                 cJSON_AddStringToObject(
                     obj, "p_max",
                     "the largest nodal pressure: mesh-dependent once the "
                     "peak at the stick-slip boundary c* forms (the "
                     "pressure there becomes singular as wear goes on), so "
                     "it grows with nodes and does not converge; compare "
                     "p_max of two meshes only at N = 0") == NULL ||
                 (cf->report_inf &&
                  (cJSON_AddStringToObject(
                       obj, "inf_profile",
                       "the profile CSV of inf samples p_inf at points that "
                       "leave out x = +-c*, where p_inf is infinite (a 1/sqrt "
                       "singularity that carries part of the load): "
                       "integrating its p column does not give the load P "
                       "back (a few per cent off); a_inf, W_inf and "
                       "W_removed_inf are of the closed form (by quadrature for a profile "
                       "table)") ==
                       NULL ||
                   cJSON_AddStringToObject(
                       obj, "inf_errors",
                       "the history entry of inf is the closed-form state "
                       "(by quadrature for a profile table), not a stepped "
                       "one: its errors are 0 (no stepping, and no mesh "
                       "error is estimated for it, whatever error_kind "
                       "says), its p_max null (p_inf has no maximum)") ==
                       NULL))
             ? -1
             : 0;
}

static cJSON *summary_json(const case_file *cf, const run_result *res,
                          const char *warnings) {
  static const char *const names[] = {
      "nodes", "a0",           "a0_discrete", "c_star", "a_inf", "W_inf",
      "W_removed_inf", "steps", "rejected_steps", "N_steady"};
  const double values[] = {res->nodes,  res->a0,    res->a0_discrete,
                           res->c_star, res->a_inf, res->W_inf,
                           res->W_removed_inf, (double)res->steps,
                           (double)res->rejections, res->N_steady};
  cJSON *root = cJSON_CreateObject();
  if (root == NULL ||
      cJSON_AddStringToObject(root, "version", fw_version_string()) == NULL ||
      cJSON_AddStringToObject(root, "case", cf->name) == NULL ||
      cJSON_AddStringToObject(root, "units",
                              case_file_units_name(cf->units)) == NULL ||
      cJSON_AddStringToObject(root, "profile",
                              cf->profile_table ? "table" : "flat_rounded") ==
          NULL ||
      cJSON_AddStringToObject(root, "error_kind", run_error_kind(cf)) ==
          NULL ||
      add_inputs(root, cf) != 0 || add_derived(root, cf) != 0 ||
      add_numbers(root, names, values, sizeof values / sizeof values[0]) ||
      (cf->nodes_auto &&
       cJSON_AddNumberToObject(root, "mesh_tol", cf->mesh_tol) == NULL) ||
      add_history(root, res) != 0 || add_output_units(root, cf) != 0 ||
      add_notes(root, cf) != 0 ||
      add_warnings(root, warnings) != 0) {
    cJSON_Delete(root);
    return NULL;
  }
  return root;
}

int summary_write_json(const case_file *cf, const run_result *res,
                       const char *warnings, FILE *fp) {
  cJSON *root = summary_json(cf, res, warnings);
  char *text = root != NULL ? cJSON_Print(root) : NULL;
  if (text != NULL) {
    fputs(text, fp);
    fputc('\n', fp);
  }
  cJSON_free(text);
  cJSON_Delete(root);
  return text != NULL ? 0 : -1;
}

/* ------------------------------------------------------------ history CSV */

/* A number at full precision; an empty cell for one that does not exist
 * (NaN), "inf" for N = infinity. */
static void cell(FILE *fp, double v, int first) {
  char buf[32];
  if (!first)
    fputc(',', fp);
  if (isnan(v))
    return;
  if (isinf(v)) {
    fputs(v > 0 ? "inf" : "-inf", fp);
    return;
  }
  number_format(buf, sizeof buf, v);
  fputs(buf, fp);
}

void summary_write_history(const case_file *cf, const run_result *res,
                           FILE *fp) {
  size_t k, j;
  fputs(HISTORY_HEADER "\n", fp);
  for (k = 0; k < res->n_history; k++) {
    const run_record *h = &res->history[k];
    cell(fp, h->N, 1);
    cell(fp, h->a, 0);
    cell(fp, h->W, 0);
    cell(fp, h->W_removed, 0);
    cell(fp, h->p_max, 0);
    cell(fp, h->wear_depth, 0);
    cell(fp, h->scar_width, 0);
    for (j = 0; j < RUN_N_ESTIMATED; j++)
      cell(fp, run_record_error(cf, h, j), 0);
    fprintf(fp, ",%s,%s\n", run_error_kind(cf), run_record_kind_name(h->kind));
  }
}
