/* The integrator's memory (fw_integ.h): the pool of fields the committed
 * state, the trial and the history point into, and the start of a run. */
#include <stdlib.h>
#include <string.h>
#include "fw_integ.h"

int fw_integ_alloc(fw_integ *ig, int M) {
  memset(ig, 0, sizeof *ig);
  ig->M = M;
  for (int k = 0; k < 2 + FW_HIST; k++)
    if (fw_fields_alloc(&ig->pool[k], M)) return FW_ERR_NOMEM;
  double **arr[] = {&ig->lerr, &ig->est.vel_w, &ig->est.err_w,
                    &ig->est_trial.vel_w, &ig->est_trial.err_w,
                    &ig->est.vel_p, &ig->est.err_p,
                    &ig->est_trial.vel_p, &ig->est_trial.err_p};
  for (size_t k = 0; k < sizeof arr / sizeof arr[0]; k++)
    if (!(*arr[k] = calloc((size_t)M + 1, sizeof **arr[k]))) return FW_ERR_NOMEM;
  ig->cur = &ig->pool[0];
  ig->trial = &ig->pool[1];
  for (int k = 0; k < FW_HIST; k++) ig->hist.past[k] = &ig->pool[2 + k];
  return FW_OK;
}

void fw_integ_free(fw_integ *ig) {
  for (int k = 0; k < 2 + FW_HIST; k++) fw_fields_free(&ig->pool[k]);
  double *arr[] = {ig->lerr, ig->est.vel_w, ig->est.err_w,
                   ig->est_trial.vel_w, ig->est_trial.err_w,
                   ig->est.vel_p, ig->est.err_p,
                   ig->est_trial.vel_p, ig->est_trial.err_p};
  for (size_t k = 0; k < sizeof arr / sizeof arr[0]; k++) free(arr[k]);
  ig->lerr = ig->est.vel_w = ig->est.err_w = NULL;
  ig->est_trial.vel_w = ig->est_trial.err_w = NULL;
  ig->est.vel_p = ig->est.err_p = NULL;
  ig->est_trial.vel_p = ig->est_trial.err_p = NULL;
}

void fw_integ_start(fw_integ *ig) {
  fw_fields *t = ig->cur;
  ig->cur = ig->trial;
  ig->trial = t;
  ig->hist.n = 0;
}
