/* The case layer: the object behind the public fw_case handle, made of the
 * model, its discretisation and its integrator, with the API's unit
 * conversions (case_create.c, case_step.c, case_results.c, estimate.c). */
#ifndef FW_CASE_H
#define FW_CASE_H

#include "fw_integ.h"
#include "fw_params.h"

struct fw_case {
  fw_model model;
  double a0;          /* closed-form a(0), the internal length scale (bars) */
  double a0_discrete; /* scaled a(0) of the discrete solver */
  fw_disc disc;
  fw_integ integ;
  int at_infinity;    /* fw_advance(c, inf): the closed-form asymptote */
  struct fw_case *fine; /* mesh-error companion on 2n elements (estimate.c) */
  struct fw_case *coarse; /* and on n/2, NULL where that mesh cannot run */
  char msg[FW_MSG_LEN];
};

/* A case from a validated model and its general profile (NULL: the flat
 * punch with rounded edges); message into msg. */
int fw_case_from_model(const fw_model *m, const fw_gprofile *gp,
                       fw_case **out, char *msg);
/* The points x[0..n-1] and out of a field getter: not NULL (n > 0), x
 * finite; the reason into c->msg. */
int fw_case_check_points(fw_case *c, size_t n, const double *x,
                         const double *out);

#endif
