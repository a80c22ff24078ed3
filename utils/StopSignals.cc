#include "utils/StopSignals.hh"

#include <petsctime.h>

#include <csignal>
#include <cstdio>

#include "utils/Format.hh"

namespace compax {

namespace {

volatile std::sig_atomic_t received = 0;
double limitStart = 0.0, limitSeconds = 0.0;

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

void SetWallTimeLimit(double start, double seconds)
{
  limitStart = start;
  limitSeconds = seconds;
}

double WallTimeLimitPassed()
{
  if (limitSeconds <= 0.0) return 0.0;
  PetscLogDouble now;
  if (PetscTime(&now)) return 0.0;
  return now - limitStart > limitSeconds ? now - limitStart : 0.0;
}

std::string WallTimeLimitText()
{
  PetscLogDouble now = limitStart;
  PetscTime(&now);
  return "wall time " + FormatReals({now - limitStart}) + " s passed -load_max_wall_time " + FormatReals({limitSeconds});
}

bool StopRequested() { return received != 0 || WallTimeLimitPassed() > 0.0; }

const char *SignalName(int signal)
{
  static char other[32];
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGINT) return "SIGINT";
  std::snprintf(other, sizeof(other), "signal %d", signal);
  return other;
}

}  // namespace compax
