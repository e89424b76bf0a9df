/*
 * Unit slips in SI case files: warnings on stderr for values that are
 * possible but implausible for their unit (R or d in mm given as m, E in
 * GPa, a specific wear rate in mm^3/(N m) given as Kw, a profile table in
 * mm), each with the value it would have in the unit it looks like; and
 * the hint on the unit of P added to a refusal for a mesh that cannot
 * resolve a very narrow contact. The ranges are wide on purpose: a hint
 * that fires on a sound case teaches users to ignore hints.
 */
#ifndef FRETWEAR_CLI_PLAUSIBILITY_H
#define FRETWEAR_CLI_PLAUSIBILITY_H

#include <stddef.h>
#include <stdio.h>

#include "case_file.h"

/* The warnings on the values of the file (before the run):
 * "fretwear: <path>: warning: line L: ...", one a line, to fp. */
void plausibility_warn_inputs(const char *path, const case_file *cf,
                              FILE *fp);

/* The warning on the contact's reach over the rounded edge, a(0) - d,
 * once a(0) is known (flat_rounded SI cases). */
void plausibility_warn_contact(const char *path, const case_file *cf,
                               double a0, FILE *fp);

/* A refusal of the mesh (msg: "... raise nodes to ..." or "no mesh up to
 * nodes ...") in an SI case: the unit of P named as a cause (not when R,
 * d or a table's unit looks wrong: that is named). */
void plausibility_mesh_hint(const case_file *cf, char *msg, size_t cap);

#endif /* FRETWEAR_CLI_PLAUSIBILITY_H */
