#include "utils/StopSignals.hh"

#include <csignal>
#include <cstdio>

namespace compax {

namespace {

volatile std::sig_atomic_t received = 0;

// Only sets the flag: the run checks it between steps, where stopping is safe.
void Record(int signal) { received = signal; }

}  // namespace

void InstallStopSignals()
{
  struct sigaction action = {};
  action.sa_handler = Record;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action: the process ends
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

int StopSignal() { return received; }

const char *SignalName(int signal)
{
  static char other[32];
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGINT) return "SIGINT";
  std::snprintf(other, sizeof(other), "signal %d", signal);
  return other;
}

}  // namespace compax
