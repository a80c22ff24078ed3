#include "solver/output/ProgressEta.hh"

#include <algorithm>
#include <cstdio>

namespace compax {

Eta EstimateEta(const ProgressState &s, const ProgressLimits &limits)
{
  Eta best{s.loadFraction > 0 ? s.elapsed * (1.0 - s.loadFraction) / s.loadFraction : 0.0, "load end"};
  const auto consider = [&](double seconds, const std::string &rule) {
    if (seconds < best.seconds) best = {std::max(seconds, 0.0), rule};
  };
  if (limits.stopDensity > 0.0 && s.density > s.density0) {
    char rule[48];
    std::snprintf(rule, sizeof(rule), "density %g", limits.stopDensity);
    consider(s.elapsed * (limits.stopDensity - s.density) / (s.density - s.density0), rule);
  }
  if (limits.maxSteps > 0 && s.implicitSteps > 0)
    consider(s.elapsed / s.implicitSteps * (limits.maxSteps - s.implicitSteps), "step limit");
  if (limits.maxWallTime > 0.0) consider(limits.maxWallTime - s.sinceStart, "wall-time limit");
  return best;
}

}  // namespace compax
