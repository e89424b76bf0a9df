/*
 * Ctrl-C and SIGTERM noted for the run to stop between stretches
 * (interrupt.h).
 */
#include "interrupt.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "output.h"

static volatile sig_atomic_t caught;
static const char *volatile at_once_who, *volatile at_once_during;

static void say(const char *text) {
  if (write(2, text, strlen(text)) < 0)
    return; /* nothing more can be done from a handler */
}

static void note(int sig) {
  caught = sig;
  if (at_once_who == NULL)
    return;
  out_remove_pending();
  say("fretwear: ");
  say(at_once_who);
  say(": interrupted by ");
  say(interrupt_name());
  say(" while ");
  say(at_once_during);
  say("; written: nothing\n");
  _exit(128 + sig);
}

void interrupt_at_once(const char *who, const char *during) {
  at_once_during = during;
  at_once_who = who;
}

void interrupt_install(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = note;
  sa.sa_flags = SA_RESETHAND; /* a second signal: the default action */
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

int interrupt_caught(void) { return (int)caught; }

const char *interrupt_name(void) {
  return caught == SIGINT ? "Ctrl-C (SIGINT)" : "SIGTERM";
}

int interrupt_status(int rc) { return caught != 0 ? 128 + (int)caught : rc; }
