/*
 * Ctrl-C and SIGTERM noted for the run to stop between stretches, said at
 * once; a second one ends the program at once (interrupt.h).
 */
#include "interrupt.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "output.h"
#include "profile_staging.h"

static volatile sig_atomic_t caught, line_open;
static const char *volatile at_once_who, *volatile at_once_during;
static const char *volatile who;
/* Where the run stops on a first signal: stopping[stop_at], written by
 * interrupt_stopping_at into the other buffer before stop_at flips. */
static char stopping[2][256];
static volatile sig_atomic_t stop_at, stop_set;

static void say(const char *text) {
  if (write(2, text, strlen(text)) < 0)
    return; /* nothing more can be done from a handler */
}

static const char *name_of(int sig) {
  return sig == SIGINT ? "Ctrl-C (SIGINT)" : "SIGTERM";
}

/* "fretwear: WHO: " (or "fretwear: "), on a line of its own. */
static void say_who(const char *of) {
  if (line_open)
    say("\n");
  line_open = 0;
  say("fretwear: ");
  if (of != NULL) {
    say(of);
    say(": ");
  }
}

static void note(int sig) {
  if (at_once_who != NULL) {
    caught = sig;
    out_remove_pending();
    profile_staging_discard_now();
    out_remove_made_dirs();
    say_who(at_once_who);
    say("interrupted by ");
    say(name_of(sig));
    say(" while ");
    say(at_once_during);
    say("; written: nothing\n");
    _exit(128 + sig);
  }
  if (caught != 0) { /* the second signal */
    out_remove_pending();
    profile_staging_discard_now();
    out_remove_made_dirs();
    say_who(who);
    say("stopped at once by a second signal (");
    say(name_of(sig));
    say("): none of this run's files were kept (their temporary files "
        "removed); any earlier files of their names are as they were "
        "before the run\n");
    _exit(128 + caught);
  }
  caught = sig;
  say_who(who);
  say(name_of(sig));
  say(": stopping ");
  say(stop_set ? stopping[stop_at] : "at the next point where it can");
  say("; ");
  say(sig == SIGINT ? "Ctrl-C" : "SIGTERM");
  say(" again stops at once, keeping none of this run's files (earlier "
      "files of their names unchanged)\n");
}

void interrupt_at_once(const char *of, const char *during) {
  at_once_during = during;
  at_once_who = of;
}

void interrupt_who(const char *of) { who = of; }

void interrupt_stopping_at(const char *where) {
  int next = 1 - (int)stop_at;
  snprintf(stopping[next], sizeof stopping[next], "%s", where);
  stop_at = next;
  stop_set = 1;
}

void interrupt_line_open(int open) { line_open = open; }

void interrupt_install(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = note;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT); /* one handler at a time */
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

int interrupt_caught(void) { return (int)caught; }

const char *interrupt_name(void) { return name_of((int)caught); }

int interrupt_status(int rc) { return caught != 0 ? 128 + (int)caught : rc; }
