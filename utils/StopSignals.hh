// Requests to stop a run early.
// SIGTERM (a batch system's time limit, `kill`) and SIGINT (Ctrl-C): the run abandons the Newton
// solve it is in (or ends its explicit stage at the current sub-step), writes every output of the
// last accepted state with status "interrupted", and exits with 128 + the signal (143, 130), as a
// shell reports a process killed by it. A second signal of either kind ends the process at once
// (the handler removes itself: SA_RESETHAND).
// The wall-time limit (-load_max_wall_time) is the other request: checked between the particles'
// meshes and after set-up (an error there: nothing is written yet), at every Newton iteration and
// every explicit sub-step, so a run stops within one iteration of it (status "stopped").
#pragma once

#include <string>

namespace compax {

// Installs the handlers (over PETSc's, which would abort). Until then the signals kill at once:
// nothing is worth saving before the first step.
void InstallStopSignals();
// The signal received since InstallStopSignals (0: none).
int StopSignal();
// "SIGTERM", "SIGINT", or "signal N".
const char *SignalName(int signal);
// The wall-time limit: `seconds` (0: none) after `start` (PetscTime).
void SetWallTimeLimit(double start, double seconds);
// Seconds since `start` when the limit has passed, else 0.
double WallTimeLimitPassed();
// "wall time 12.3 s passed -load_max_wall_time 10" (at the moment of the call).
std::string WallTimeLimitText();
// A signal was received or the wall-time limit has passed.
bool StopRequested();

}  // namespace compax
