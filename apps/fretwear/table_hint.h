/*
 * The refusal of a case whose profile is a table, in the table's words:
 * what the table spans (x, and f above its centre), where its flat centre
 * ends (the library's d of a table case), and, in an SI case, the x_unit
 * and f_unit that would make it the size of a contact pad.
 */
#ifndef FRETWEAR_CLI_TABLE_HINT_H
#define FRETWEAR_CLI_TABLE_HINT_H

#include <stddef.h>

#include "case_file.h"

/* Rewrite the library's refusal msg (of capacity cap) of the table case cf:
 * its words about d become words about the table, and the table's span and
 * any unit fix are appended; slip: the slip zone's width a(0) - c* if the
 * contact at N = 0 is known (NaN if not), which bounds the smoothing
 * cutoff proposed. Nothing happens for a case without a table. */
void table_hint(const case_file *cf, double slip, char *msg, size_t cap);

/* In an SI table case, the unit fix as "for the size of a contact pad, x
 * looks like mm (write x_unit = mm) ... in [profile]" into text; 1 if
 * there is one. outside_only: only for a table that in its given units is
 * no contact pad at all (x beyond 0.02 to 50 mm, or a mean slope beyond
 * 1e-4 to 0.3), for a warning before the run. */
int table_unit_fix(const case_file *cf, int outside_only, char *text,
                   size_t cap);

#endif /* FRETWEAR_CLI_TABLE_HINT_H */
