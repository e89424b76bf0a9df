/*
 * Ctrl-C (SIGINT) and SIGTERM: the handler only notes the signal; a run
 * looks at it between its stretches of stepping and stops there as a
 * failed run does (its temporary files removed, the history up to then
 * written), and the program then exits with 128 + the signal's number.
 * A second signal ends the program at once (the default action).
 * Around a library call that cannot stop part way (nodes = auto's search
 * of n), interrupt_at_once makes the first signal end the program at
 * once: its temporary files removed, what was interrupted said on
 * stderr, exit 128 + the signal's number.
 */
#ifndef FRETWEAR_CLI_INTERRUPT_H
#define FRETWEAR_CLI_INTERRUPT_H

/* Install the handler for SIGINT and SIGTERM. */
void interrupt_install(void);

/* From now on a signal ends the program at once, saying "fretwear: WHO:
 * interrupted by Ctrl-C (SIGINT) while DURING; written: nothing"; who
 * NULL: back to noting the signal. The strings must outlive the call. */
void interrupt_at_once(const char *who, const char *during);

/* The signal caught (SIGINT or SIGTERM), 0 while none. */
int interrupt_caught(void);

/* "Ctrl-C (SIGINT)" or "SIGTERM": the signal caught, for messages. */
const char *interrupt_name(void);

/* The exit status: 128 + the signal caught, or rc if none was. */
int interrupt_status(int rc);

#endif /* FRETWEAR_CLI_INTERRUPT_H */
