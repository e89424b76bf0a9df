/*
 * Ctrl-C (SIGINT) and SIGTERM: the handler only notes the signal; a run
 * looks at it between its stretches of stepping and stops there as a
 * failed run does (its temporary files removed, the history up to then
 * written), and the program then exits with 128 + the signal's number.
 * A second signal ends the program at once (the default action).
 */
#ifndef FRETWEAR_CLI_INTERRUPT_H
#define FRETWEAR_CLI_INTERRUPT_H

/* Install the handler for SIGINT and SIGTERM. */
void interrupt_install(void);

/* The signal caught (SIGINT or SIGTERM), 0 while none. */
int interrupt_caught(void);

/* "Ctrl-C (SIGINT)" or "SIGTERM": the signal caught, for messages. */
const char *interrupt_name(void);

/* The exit status: 128 + the signal caught, or rc if none was. */
int interrupt_status(int rc);

#endif /* FRETWEAR_CLI_INTERRUPT_H */
