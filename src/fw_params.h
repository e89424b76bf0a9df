/* The parameter layer: a validated parameter set reduced to the
 * dimensionless model (6.1) every case is built from (params.c). */
#ifndef FW_PARAMS_H
#define FW_PARAMS_H

#include "fw_profile.h"

typedef struct {
  double P, Q, Kw, d, gamma, kappa, kt; /* bars */
  double mu;                            /* NAN when not given */
  int has_mu;
  int nodes;
  int refine; /* the mesh of nodes, each element split into 2^refine
                 (refine < 0: 2^-refine joined, rounding up; the coarse
                 mesh-error companion) */
  int scheme; /* fw_scheme of fw_step_block */
  double rtol, atol; /* fw_advance's tolerances (atol in the caller's w units) */
  fw_units units;
  /* SI scales (1 for dimensionless): x_SI = Lx * x_bar etc. */
  double Lx, Lp, Lq, Ls, Lw, LW;
} fw_model;

/* Validate prm and reduce it to a dimensionless model; message into msg. */
int fw_params_to_model(const fw_params *prm, fw_model *m, char *msg);
/* The general profile of a parameter set, NULL when none was set. */
const fw_gprofile *fw_params_profile(const fw_params *prm);
/* The message buffer of a parameter set (fw_case_create reports there). */
char *fw_params_msgbuf(fw_params *prm);

#endif
