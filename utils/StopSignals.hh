// SIGTERM (a batch system's time limit, `kill`) and SIGINT (Ctrl-C) as a request to stop: the run
// finishes the step it is in, writes every output with status "interrupted", and exits with
// 128 + the signal (143, 130), as a shell reports a process killed by it. A second signal of
// either kind ends the process at once (the handler removes itself: SA_RESETHAND).
#pragma once

namespace compax {

// Installs the handlers (over PETSc's, which would abort). Until then the signals kill at once:
// nothing is worth saving before the first step.
void InstallStopSignals();
// The signal received since InstallStopSignals (0: none).
int StopSignal();
// "SIGTERM", "SIGINT", or "signal N".
const char *SignalName(int signal);

}  // namespace compax
