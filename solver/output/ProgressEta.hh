// The progress line's estimate of the time left: each rule that can end the run is extrapolated
// linearly from the run so far, and the first to be met wins, so a run that will stop at a density
// or a limit does not show the time to the end of the load (issue 27, item 7).
#pragma once

#include <string>

namespace compax {

// The stop rules a run was given (0: not given).
struct ProgressLimits {
  double stopDensity = 0.0;  // -stop_relative_density
  int maxSteps = 0;          // -load_max_steps (implicit steps)
  double maxWallTime = 0.0;  // -load_max_wall_time, from start-up
};

struct ProgressState {
  double elapsed = 0.0;       // s since the first step
  double sinceStart = 0.0;    // s since start-up (the wall-time limit's clock)
  double loadFraction = 0.0;  // t / t_end
  double density0 = 0.0, density = 0.0;  // relative density at the first row and now (die runs)
  int implicitSteps = 0;
};

struct Eta {
  double seconds = 0.0;
  std::string rule;  // "load end", "density 0.9", "step limit", "wall-time limit"
};

Eta EstimateEta(const ProgressState &s, const ProgressLimits &limits);

}  // namespace compax
