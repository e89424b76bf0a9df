/*
 * Unit slips in SI case files: warnings on stderr for values that are
 * possible but implausible for their unit (R or d in mm given as m, E in
 * GPa, a specific wear rate in mm^3/(N m) given as Kw, a profile table in
 * mm), each with the value it would have in the unit it looks like; and
 * the hints on the units of d, Q_star and P added to a refusal for a mesh
 * that cannot resolve a thin slip zone or a narrow edge. The ranges are wide on purpose: a hint
 * that fires on a sound case teaches users to ignore hints.
 */
#ifndef FRETWEAR_CLI_PLAUSIBILITY_H
#define FRETWEAR_CLI_PLAUSIBILITY_H

#include <stddef.h>
#include <stdio.h>

#include "case_file.h"

/* Each of the plausibility_warn_ functions returns how many warnings it
 * wrote. */

/* The warnings on the values of the file (before the run):
 * "fretwear: <path>: warning: line L: ...", one a line, to fp. */
int plausibility_warn_inputs(const char *path, const case_file *cf,
                              FILE *fp);

/* The warnings once a(0) and c* are known: the contact's reach over the
 * rounded edge, a(0) - d (flat_rounded SI cases); a contact narrower than
 * 50 um or a mean pressure above E/20 (the unit of P; SI cases); a
 * smoothing cutoff wider than 3 times the slip zone (table cases). */
int plausibility_warn_contact(const char *path, const case_file *cf,
                               double a0, double c_star, FILE *fp);

/* The mesh elements either side of the stick-slip boundary c* within
 * which the stresses of fretwear stress and fatigue are not resolved:
 * measured on the punch of examples/fatigue_punch_si.ini at N = 1e6
 * (README, Fatigue), Findley beyond 3 elements of c* was within 2 % of
 * its value on n = 800 at n = 100, 200 and 400, and 0.5 to 19 % off
 * within them at 1 to 10 um (more the nearer c*). */
#define SINGULAR_ELEMENTS 3

/* The warnings of fretwear stress and fatigue: [fatigue] L (NAN: not
 * given) above 5 a(0); every point of the file points (x, z, n of them)
 * farther than 10 a(0) from the contact; points nearer to (+-c*, 0) than
 * the band the mesh does not resolve there, SINGULAR_ELEMENTS elements:
 * band_in on the stick side (|x| < c*), band_out on the slip side (the
 * stick-slip boundary, where the stresses are singular and grow with the
 * mesh). */
int plausibility_warn_fatigue(const char *path, const case_file *cf,
                               double L, double a0, double c_star,
                               double band_in, double band_out,
                               const char *points,
                               size_t n, const double *x, const double *z,
                               FILE *fp);

/* A refusal of the mesh (msg: "... raise nodes to ..." or "no mesh up to
 * nodes ...") in an SI case: the likelier unit slip put before the advice
 * of the refusal, "..., which would explain this: <msg>": a d above 0.1 m
 * or 10 R (in mm), a Q_star / (mu P) below 0.01 (Q_star in N/mm), a mean
 * pressure below 1e-5 E (P, and Q_star, in N/mm); else the unit of P
 * appended as a possible cause (not when R or a table's unit looks wrong:
 * that is named). */
void plausibility_mesh_hint(const case_file *cf, char *msg, size_t cap);

/* A refusal of the stepping (msg: "the stepping could not go on ...") in
 * an SI case: the likelier unit slip of plausibility_mesh_hint put before
 * it, "..., which would explain this: <msg>" (none appended). */
void plausibility_stepping_hint(const case_file *cf, char *msg, size_t cap);

/* The library's refusal of a derived dimensionless value of an SI case
 * (msg: "the SI values give P_bar = ..., and P_bar must be ..."), put in
 * the case's SI keys, with their values and lines, and the fix of the one
 * whose value looks like another unit (E in GPa, Kw given as k in
 * mm^3/(N m)) first: "line 9: E = 115 Pa is in GPa or MPa, likely (...): E
 * is in Pa, and 115 GPa is E = 115e9. The values ... give P_bar = ...".
 * Other messages are left as they are. */
void plausibility_derived_refusal(const case_file *cf, char *msg,
                                  size_t cap);

/* The refusal of --strict after n warnings (n > 0), to err: "--strict:
 * the warning above is a refusal: ... (nothing was run)", or with ran
 * "(nothing was written)". */
void plausibility_refusal(int n, int ran, char *err, size_t errlen);

#endif /* FRETWEAR_CLI_PLAUSIBILITY_H */
