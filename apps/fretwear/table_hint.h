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
 * any unit fix are appended. Nothing happens for a case without a table. */
void table_hint(const case_file *cf, char *msg, size_t cap);

#endif /* FRETWEAR_CLI_TABLE_HINT_H */
