/*
 * Ctrl-C (SIGINT) and SIGTERM: the first signal is noted and said at once
 * on stderr ("fretwear: CASE: Ctrl-C (SIGINT): stopping at N = ..., where
 * the current stretch of stepping ends; Ctrl-C again stops at once, ...");
 * a run looks at it between its stretches of stepping and stops there as
 * a failed run does, and the program then exits with 128 + the signal's
 * number. A second signal ends the program at once: the temporary files
 * (output.h) and the staged profiles (profile_staging.h) removed, so the
 * files of the outputs' names are those from before the run, and said on
 * stderr. Around a library call that cannot stop part way (nodes =
 * auto's search of n), interrupt_at_once makes the first signal end the
 * program at once in the same way.
 */
#ifndef FRETWEAR_CLI_INTERRUPT_H
#define FRETWEAR_CLI_INTERRUPT_H

/* Install the handler for SIGINT and SIGTERM. */
void interrupt_install(void);

/* From now on a signal ends the program at once, saying "fretwear: WHO:
 * interrupted by Ctrl-C (SIGINT) while DURING; written: nothing"; who
 * NULL: back to noting the signal. The strings must outlive the call. */
void interrupt_at_once(const char *who, const char *during);

/* The case file the messages of a signal name (NULL: none); it must
 * outlive the run. */
void interrupt_who(const char *who);

/* Where the run stops on a first signal, for its message: "at N = 316,
 * where the current stretch of stepping ends" (copied). */
void interrupt_stopping_at(const char *where);

/* Whether stderr's last line is open (a progress line being redrawn): a
 * signal's message then starts on a new line. */
void interrupt_line_open(int open);

/* The signal caught (SIGINT or SIGTERM), 0 while none. */
int interrupt_caught(void);

/* "Ctrl-C (SIGINT)" or "SIGTERM": the signal caught, for messages. */
const char *interrupt_name(void);

/* The exit status: 128 + the signal caught, or rc if none was. */
int interrupt_status(int rc);

#endif /* FRETWEAR_CLI_INTERRUPT_H */
