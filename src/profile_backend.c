/* The two profile families behind one table of operations (fw_profile.h):
 * the flat punch with rounded edges in closed form (7.1), (7.2), (5.1)-(5.7)
 * (profile.c, stick.c, asymptotic.c), and a general profile, tabulated or a
 * caller's function, by quadrature (stick_general.c,
 * asymptotic_general.c). The layers above call through the table only. */
#include <math.h>
#include <stdlib.h>
#include "fw_profile.h"

/* ---- the flat punch with rounded edges; data: its scaled d */
static double closed_f(void *data, double X) {
  return fw_profile_f(X, *(double *)data);
}
static int closed_halfwidth(void *data, double load, double *a, char *msg) {
  return fw_stick_solve(load, *(double *)data, a, msg);
}
static int closed_pressure(void *data, double x, double a, double *p,
                           char *msg) {
  (void)msg;
  *p = fw_punch_pressure(x, a, *(double *)data);
  return FW_OK;
}
static int closed_asym_solve(void *data, double P, double Q, double cstar,
                             double *a_inf, double *W, char *msg) {
  return fw_asym_solve(P, Q, *(double *)data, cstar, a_inf, W, msg);
}
static int closed_asym_pressure(void *data, double x, double P, double Q,
                                double cstar, double *p, char *msg) {
  (void)msg;
  *p = fw_asym_pressure(x, P, Q, *(double *)data, cstar);
  return FW_OK;
}
static int closed_asym_wear(void *data, double x, double P, double Q,
                            double cstar, double a_inf, double *w, char *msg) {
  (void)msg;
  *w = fw_asym_wear_removed(x, P, Q, *(double *)data, cstar, a_inf);
  return FW_OK;
}
static int closed_status(void *data, char *msg) {
  (void)data;
  (void)msg;
  return FW_OK;
}
static double closed_end(void *data) {
  (void)data;
  return HUGE_VAL;
}
static const fw_gprofile *closed_definition(void *data) {
  (void)data;
  return NULL;
}

static const fw_profile_ops closed_ops = {
    "flat_rounded",   closed_f,      closed_halfwidth,    closed_pressure,
    closed_asym_solve, closed_asym_pressure, closed_asym_wear,
    closed_status,    closed_end,    closed_definition, free};

/* ---- a general profile; data: its fw_gprofile */
static double general_f(void *data, double X) {
  double F, Fp;
  fw_gprofile_eval(data, X, &F, &Fp);
  return F;
}
static int general_halfwidth(void *data, double load, double *a, char *msg) {
  return fw_general_halfwidth(data, load, a, msg);
}
static int general_pressure(void *data, double x, double a, double *p,
                            char *msg) {
  return fw_general_pressure(data, x, a, p, msg);
}
static int general_asym_solve(void *data, double P, double Q, double cstar,
                              double *a_inf, double *W, char *msg) {
  return fw_gasym_solve(data, P, Q, cstar, a_inf, W, msg);
}
static int general_asym_pressure(void *data, double x, double P, double Q,
                                 double cstar, double *p, char *msg) {
  return fw_gasym_pressure(data, x, P, Q, cstar, p, msg);
}
static int general_asym_wear(void *data, double x, double P, double Q,
                             double cstar, double a_inf, double *w,
                             char *msg) {
  return fw_gasym_wear_removed(data, x, P, Q, cstar, a_inf, w, msg);
}
static int general_status(void *data, char *msg) {
  return fw_gprofile_status(data, msg);
}
static double general_end(void *data) { return fw_gprofile_end(data); }
static const fw_gprofile *general_definition(void *data) { return data; }
static void general_destroy(void *data) { fw_gprofile_free(data); }

static const fw_profile_ops general_ops = {
    "general",          general_f,      general_halfwidth, general_pressure,
    general_asym_solve, general_asym_pressure, general_asym_wear,
    general_status,     general_end,    general_definition, general_destroy};

/* a(0) by quadrature (the length scale), then the profile in the scaled
 * units; d is the end of its flat part, which lies in the stick zone,
 * inside a(0) (scaled: 1). */
static int general_create(const fw_gprofile *src, double P, fw_profile *pr,
                          double *a0, char *msg) {
  fw_gprofile *gp = NULL;
  int st = fw_gprofile_copy(src, &gp, msg);
  if (st) return st;
  pr->ops = &general_ops;
  pr->data = gp;
  st = fw_gprofile_prepare(gp, 1.0, msg);
  if (!st) st = fw_general_halfwidth(gp, P, a0, msg);
  if (!st) st = fw_gprofile_prepare(gp, *a0, msg);
  if (!st) pr->d = fw_gprofile_flat(gp, 1.0);
  return st;
}

int fw_profile_create(const fw_gprofile *gp, double d_bar, double P_bar,
                      fw_profile *out, double *a0, char *msg) {
  out->ops = NULL;
  out->data = NULL;
  out->d = 0;
  if (gp) return general_create(gp, P_bar, out, a0, msg);
  int st = fw_halfwidth_solve(P_bar, d_bar, a0, msg);
  if (st) return st;
  double *d = malloc(sizeof *d);
  if (!d) return fw_error(msg, FW_ERR_NOMEM, "out of memory (profile)");
  *d = d_bar / *a0;
  out->ops = &closed_ops;
  out->data = d;
  out->d = *d;
  return FW_OK;
}

void fw_profile_destroy(fw_profile *pr) {
  if (pr->ops) pr->ops->destroy(pr->data);
  pr->ops = NULL;
  pr->data = NULL;
}
