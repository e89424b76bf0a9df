/* Cases run at once in several threads give bit-identical results to the
 * same cases run one after the other: no global mutable state. Scenarios:
 * two closed-form punches stepped in blocks, a tabulated profile (its own
 * interpolation state), a caller's profile function (called from the
 * thread that steps), and fw_advance with the mesh-error companion and the
 * error estimates (a second case inside the first). */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include "fretwear.h"

#define NX 64

#define NT 5 /* threads */

typedef struct {
  double Q, gamma;
  int table;   /* the flat punch as a profile table instead of d */
  int func;    /* ... or as a profile function */
  int advance; /* fw_advance with the mesh-error companion */
  int status;
  double a, W, p[NX], s[NX], err[3];
} job;

/* The flat punch with rounded edges (7.1), d = 0.002, as a function. */
static int punch(double x, void *user, double *f, double *fp) {
  const double *d = user;
  double u = x - *d;
  *f = u > 0 ? 0.5 * u * u : 0.0;
  *fp = u > 0 ? u : 0.0;
  return 0;
}
static const double PUNCH_D = 0.002;

static void *run(void *arg) {
  job *j = arg;
  fw_params *prm;
  fw_case *c = NULL;
  double x[NX];
  for (int i = 0; i < NX; i++) x[i] = -6e-3 + 12e-3 * i / (NX - 1);
  fw_params_create(FW_UNITS_DIMENSIONLESS, &prm);
  const struct { fw_param k; double v; } set[] = {
      {FW_P_BAR, 0.631e-5}, {FW_Q_BAR, j->Q}, {FW_KW_BAR, 0.0495},
      {FW_D_BAR, 0.002}, {FW_GAMMA, j->gamma}, {FW_KAPPA_BAR, 1.1},
      {FW_KT_BAR, 0.57}, {FW_MU, 0.5}, {FW_NODES, 100},
      {FW_SCHEME, FW_SCHEME_BDF2}};
  j->status = FW_OK;
  for (size_t i = 0; i < sizeof set / sizeof set[0] && !j->status; i++)
    if (!(j->table || j->func) || set[i].k != FW_D_BAR)
      j->status = fw_params_set(prm, set[i].k, set[i].v);
  if (j->table && !j->status) {
    double tx[49], tf[49];
    for (int k = 0; k < 49; k++) {
      tx[k] = 0.012 * k / 48;
      tf[k] = tx[k] > 0.002 ? 0.5 * (tx[k] - 0.002) * (tx[k] - 0.002) : 0.0;
    }
    j->status = fw_params_set_profile_table(prm, 49, tx, tf);
  }
  if (j->func && !j->status)
    j->status = fw_params_set_profile_function(prm, punch, (void *)&PUNCH_D);
  if (!j->status) j->status = fw_case_create(prm, &c);
  if (j->advance && !j->status) {
    j->status = fw_advance(c, 1e4);
    if (!j->status) j->status = fw_estimate_mesh_error(c);
    for (int k = 0; k < 3 && !j->status; k++)
      j->status = fw_get_scalar_error(c, FW_SCALAR_W, (fw_error_kind)k, &j->err[k]);
  }
  for (double N = j->advance ? 1e5 : 0; !j->status && N < 1e5;) {
    double dN = N < 50 ? 1 : 0.02 * N;
    int st;
    while ((st = fw_step_block(c, dN)) == FW_ERR_STEP_REJECTED ||
           st == FW_ERR_NO_CONVERGENCE)
      dN /= 2;
    j->status = st ? st : fw_get_cycles(c, &N);
  }
  if (!j->status) j->status = fw_get_half_width(c, &j->a);
  if (!j->status) j->status = fw_get_wear_volume(c, &j->W);
  if (!j->status) j->status = fw_get_pressure(c, NX, x, j->p);
  if (!j->status) j->status = fw_get_sigma_xx(c, NX, x, j->s);
  fw_case_destroy(c);
  fw_params_destroy(prm);
  return NULL;
}

int main(void) {
  job seq[NT] = {{.Q = 0.31e-5, .gamma = 0.5},
                 {.Q = 0.788e-6, .gamma = 0.0},
                 {.Q = 0.31e-5, .gamma = 0.0, .table = 1},
                 {.Q = 0.31e-5, .gamma = 0.5, .func = 1},
                 {.Q = 0.31e-5, .gamma = 0.0, .advance = 1}};
  job par[NT];
  memcpy(par, seq, sizeof par);
  for (int k = 0; k < NT; k++) run(&seq[k]);
  pthread_t t[NT];
  for (int k = 0; k < NT; k++)
    if (pthread_create(&t[k], NULL, run, &par[k])) return 2;
  for (int k = 0; k < NT; k++) pthread_join(t[k], NULL);
  int bad = 0;
  for (int k = 0; k < NT; k++) {
    if (seq[k].status || par[k].status) {
      printf("case %d: status %d / %d\n", k, seq[k].status, par[k].status);
      bad = 1;
    }
    if (memcmp(&seq[k], &par[k], sizeof seq[k]) != 0) {
      printf("case %d: threaded results differ from sequential\n", k);
      bad = 1;
    }
  }
  puts(bad ? "FAILED" : "five threads: bit-identical to sequential runs");
  return bad;
}
