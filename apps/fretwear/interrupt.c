/*
 * Ctrl-C and SIGTERM noted for the run to stop between stretches
 * (interrupt.h).
 */
#include "interrupt.h"

#include <signal.h>
#include <string.h>

static volatile sig_atomic_t caught;

static void note(int sig) { caught = sig; }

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
